//! `decflow-native`: the commands of the JS CLI (`cli/decflow.mjs`) with the same options and JSON,
//! from the same kernels, natively — for meshes whose factors do not fit wasm32's 4 GB
//! (docs/huge-meshes.md#huge-native). `npx decflow --native <command> …` builds and runs it, and
//! the WASM CLI runs it by itself when its estimate says a factor will not fit (`cli/memory.mjs`).
//!
//! Each command is one module in `commands/` (an `Args` struct and `run`) plus one line in
//! [`Command`]. The choices (Laplacians, solvers, …) are the kernels' named choices: their names
//! and descriptions in `--help` and their checks come from the kernels ([`choice`]), never from
//! a list written here. JSON is written as `JSON.stringify` writes it ([`js`]), so both builds print
//! the same bytes. Errors go to stderr as `decflow: …` with exit code 1 (2 for usage errors), as
//! in the JS CLI.

mod choice;
mod commands;
mod io;
mod js;

use clap::{Parser, Subcommand};

/// decflow (native): Discrete Exterior Calculus and geometric flows, from the command line.
#[derive(Parser)]
#[command(name = "decflow-native", version = decflow_kernels::KERNELS_VERSION, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// print the decflow and kernels versions
    Version(commands::version::Args),
    /// run a curve flow on a closed polygon
    Curve(commands::curve::Args),
    /// topology and diagnostics of an OBJ mesh
    Info(commands::info::Args),
    /// DEC operators (d0, d1, hodge stars, a Laplacian) of an OBJ mesh
    Ops(commands::ops::Args),
    /// implicit mean curvature flow of an OBJ mesh
    Mcf(commands::mcf::Args),
    /// conformal curvature flow (spin transformations) of a closed OBJ mesh (any genus)
    Conformal(commands::conformal::Args),
    /// f-vector, Euler characteristic, Betti numbers (and Hodge stars with --dual) of a simplicial complex
    Complex(commands::complex::Args),
    /// Betti numbers over ℚ and ℤ₂ and homology generators (H1, H2) of a mesh or complex
    Cycles(commands::cycles::Args),
    /// Hodge decomposition of a 1-form on a closed surface (exact, coexact, harmonic)
    Hodge(commands::hodge::Args),
    /// solve the Poisson problem Δφ = ρ − ρ̄ on a surface
    Poisson(commands::poisson::Args),
}

/// Parses the arguments; an unknown option is refused as the JS CLI refuses it (`unknown option
/// --x`, exit code 1), other usage errors with clap's message (exit code 2).
fn parse() -> Cli {
    Cli::try_parse().unwrap_or_else(|e| {
        use clap::error::{ContextKind, ContextValue, ErrorKind};
        if e.kind() == ErrorKind::UnknownArgument {
            if let Some(ContextValue::String(arg)) = e.get(ContextKind::InvalidArg) {
                if let Some(name) = arg.strip_prefix("--") {
                    eprintln!("decflow: unknown option --{}", name.split('=').next().unwrap_or(name));
                    std::process::exit(1);
                }
            }
        }
        e.exit()
    })
}

fn main() {
    let cli = parse();
    let result = match cli.command {
        Command::Version(a) => commands::version::run(a),
        Command::Curve(a) => commands::curve::run(a),
        Command::Info(a) => commands::info::run(a),
        Command::Ops(a) => commands::ops::run(a),
        Command::Mcf(a) => commands::mcf::run(a),
        Command::Conformal(a) => commands::conformal::run(a),
        Command::Complex(a) => commands::complex::run(a),
        Command::Cycles(a) => commands::cycles::run(a),
        Command::Hodge(a) => commands::hodge::run(a),
        Command::Poisson(a) => commands::poisson::run(a),
    };
    match result {
        Ok(text) => io::print(&text),
        Err(e) => {
            if !e.partial.is_empty() {
                io::print(&e.partial);
            }
            eprintln!("decflow: {}", e.message);
            std::process::exit(e.code);
        }
    }
}
