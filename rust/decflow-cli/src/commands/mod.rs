//! One module per command (module docs of `main`).
pub mod complex;
pub mod conformal;
pub mod curve;
pub mod cycles;
pub mod dec_input;
pub mod hodge;
pub mod info;
pub mod mcf;
pub mod ops;
pub mod poisson;
pub mod surface_run;
pub mod version;
