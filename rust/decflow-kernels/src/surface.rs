//! The surface flows behind one constructor: [`SurfaceFlowKind`] names them, [`SurfaceOptions`] is
//! the options object (`{"flow": "mcf", "laplacian": "cotan", …}`, `{"flow": "explicit-mcf", …}`
//! with the same keys, or `{"flow": "conformal", …}`),
//! and [`surface_stepper`] builds the [`SurfaceStepper`] it names.

use decflow_conformal::{ConformalFlow, ConformalOptions};
use decflow_core::{ChoiceMetadata, Coded, ErrorCode, KernelError, NamedChoice, SurfaceStepper};
use decflow_dec::TriangleMesh;
use decflow_mcf::{ExplicitMcf, ImplicitMcf, McfOptions, DEFAULT_EXPLICIT_FRACTION};
use serde_json::{Map, Value};

/// Facts about a surface flow.
pub struct SurfaceFlowSpec {
    /// Whether callers use the adaptive step ([`crate::adaptive`]) by default: on for the conformal
    /// flow, whose refusals (flipped triangles on a large τ) a smaller τ fixes; off for MCF, whose
    /// step the user gives in world units.
    pub adaptive_default: bool,
    /// The default step in the flow's scale-free unit (MCF: multiples of its time unit, h² or 1;
    /// conformal: τ, [`decflow_conformal::DEFAULT_TAU`]; explicit MCF: the fraction of its stable
    /// limit, [`decflow_mcf::DEFAULT_EXPLICIT_FRACTION`]).
    pub default_step: f64,
}

impl ChoiceMetadata for SurfaceFlowSpec {
    fn metadata(&self) -> Map<String, Value> {
        let mut m = Map::new();
        m.insert("adaptive_default".into(), Value::from(self.adaptive_default));
        m.insert("default_step".into(), Value::from(self.default_step));
        m
    }
}

decflow_core::named_choice! {
    /// The surface flows.
    pub enum SurfaceFlowKind: SurfaceFlowSpec {
        what = "surface flow", default = Mcf;
        /// Implicit mean curvature flow with any Laplacian (Desbrun et al. 1999).
        Mcf { name: "mcf", label: "mean curvature flow",
            description: "Implicit mean curvature flow (M + tL) f' = M f with a Laplacian of the operator layer.",
            spec: SurfaceFlowSpec { adaptive_default: false, default_step: 1.0 } },
        /// Conformal curvature flow by spin transformations (Crane, Pinkall, Schröder 2013).
        Conformal { name: "conformal", label: "conformal (spin transformations)",
            description: "Conformal Willmore flow in curvature space realised by spin transformations; closed surfaces of any genus.",
            spec: SurfaceFlowSpec { adaptive_default: true, default_step: decflow_conformal::DEFAULT_TAU } },
        /// Explicit (forward Euler) mean curvature flow with any Laplacian, its step a fraction of
        /// the stable limit 2/λ_max(M⁻¹L) (Desbrun et al. 1999; docs/mcf.md#mcf-explicit).
        ExplicitMcf { name: "explicit-mcf", label: "explicit mean curvature flow",
            description: "Forward Euler mean curvature flow f ← f − t M⁻¹L f, its step a fraction (default 0.9) of the stable limit 2/λ_max(M⁻¹L) estimated by power iteration.",
            spec: SurfaceFlowSpec { adaptive_default: false, default_step: DEFAULT_EXPLICIT_FRACTION } },
    }
}

/// The options of one surface flow.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SurfaceOptions {
    /// Implicit MCF.
    Mcf(McfOptions),
    /// Explicit MCF (the same options; the solver ones are not used).
    ExplicitMcf(McfOptions),
    /// The conformal flow.
    Conformal(ConformalOptions),
}

fn invalid(m: impl std::fmt::Display) -> KernelError {
    KernelError::new(ErrorCode::InvalidOption, format!("invalid options: {m}"))
}

impl SurfaceOptions {
    /// Which flow.
    pub fn kind(&self) -> SurfaceFlowKind {
        match self {
            SurfaceOptions::Mcf(_) => SurfaceFlowKind::Mcf,
            SurfaceOptions::Conformal(_) => SurfaceFlowKind::Conformal,
            SurfaceOptions::ExplicitMcf(_) => SurfaceFlowKind::ExplicitMcf,
        }
    }

    /// From a JSON object: `flow` (a [`SurfaceFlowKind`] name, default `mcf`) and that flow's
    /// options (camelCase keys, all optional, unknown ones refused).
    ///
    /// Errors: `invalid-option` naming the bad key or value.
    pub fn from_json(json: &str) -> Result<Self, KernelError> {
        let v: Value = if json.trim().is_empty() { Value::Object(Map::new()) } else { serde_json::from_str(json).map_err(invalid)? };
        let Value::Object(mut m) = v else { return Err(invalid("expected a JSON object")) };
        let kind = match m.remove("flow") {
            None => SurfaceFlowKind::default(),
            Some(Value::String(s)) => SurfaceFlowKind::from_name_or_message(&s).map_err(invalid)?,
            Some(other) => return Err(invalid(format!("flow must be a string, not {other}"))),
        };
        let rest = Value::Object(m);
        Ok(match kind {
            SurfaceFlowKind::Mcf => SurfaceOptions::Mcf(serde_json::from_value(rest).map_err(invalid)?),
            SurfaceFlowKind::Conformal => SurfaceOptions::Conformal(serde_json::from_value(rest).map_err(invalid)?),
            SurfaceFlowKind::ExplicitMcf => SurfaceOptions::ExplicitMcf(serde_json::from_value(rest).map_err(invalid)?),
        })
    }
}

/// The stepper the options name, on `mesh` at `positions`.
///
/// Errors: the flow's set-up errors with their codes (bad positions, no faces, invalid options,
/// a mesh the flow or its Laplacian refuses).
pub fn surface_stepper(
    mesh: TriangleMesh,
    positions: Vec<[f64; 3]>,
    options: SurfaceOptions,
) -> Result<Box<dyn SurfaceStepper>, KernelError> {
    Ok(match options {
        SurfaceOptions::Mcf(o) => Box::new(ImplicitMcf::new(mesh, positions, o).map_err(|e| e.kernel_error())?),
        SurfaceOptions::Conformal(o) => Box::new(ConformalFlow::new(mesh, positions, o).map_err(|e| e.kernel_error())?),
        SurfaceOptions::ExplicitMcf(o) => Box::new(ExplicitMcf::new(mesh, positions, o).map_err(|e| e.kernel_error())?),
    })
}
