//! `version [--json]`: the decflow version (package.json's, as the JS CLI prints it) and the
//! kernels version compiled into this binary.

use crate::io::CliError;

/// package.json, read at compile time (cargo rebuilds when it changes).
const PACKAGE_JSON: &str = include_str!("../../../../package.json");

/// Prints the decflow version and the kernels version compiled into the native build.
#[derive(clap::Args)]
pub struct Args {
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let pkg: serde_json::Value = serde_json::from_str(PACKAGE_JSON).expect("package.json is JSON");
    let version = pkg["version"].as_str().unwrap_or("unknown").to_string();
    let kernels = decflow_kernels::KERNELS_VERSION;
    if a.json {
        #[derive(serde::Serialize)]
        struct Info<'a> {
            version: &'a str,
            kernels_version: &'a str,
        }
        return Ok(crate::js::to_json(&Info { version: &version, kernels_version: kernels }) + "\n");
    }
    Ok(format!("decflow {version} (kernels {kernels})\n"))
}
