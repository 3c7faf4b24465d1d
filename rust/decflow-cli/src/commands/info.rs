//! `info mesh.obj [--json]`: topology and diagnostics (the kernels' `MeshReport`, as `decflow info`).

use crate::io::{input, load_mesh, CliError};
use decflow_kernels::dec::diagnostics::report::MeshReport;

/// Topology and diagnostics of an OBJ mesh. JSON keys: vertices, edges, faces, euler_characteristic,
/// components, boundary_loops (count), betti (list), manifold (bool), problems (list of
/// {kind, count, vertices/edges/faces/pairs}), plus closed, consistently_oriented, genus, warnings.
#[derive(clap::Args)]
pub struct Args {
    /// the OBJ file
    mesh: Option<String>,
    /// machine-readable output on stdout
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<String, CliError> {
    let path = input(&a.mesh, "OBJ mesh")?;
    let m = load_mesh(path)?;
    let r = MeshReport::new(&m.mesh, &m.positions, m.source);
    if a.json {
        return Ok(crate::js::to_json(&r) + "\n");
    }
    let genus = r.genus.map_or(String::new(), |g| format!(", genus {g}"));
    let mut lines = vec![
        format!("{path}: {} vertices, {} edges, {} faces", r.vertices, r.edges, r.faces),
        format!(
            "Euler characteristic {}, Betti numbers ({}, {}, {}){genus}",
            r.euler_characteristic, r.betti[0], r.betti[1], r.betti[2]
        ),
        format!(
            "{} component(s), {} boundary loop(s), {}, {}",
            r.components,
            r.boundary_loops,
            if r.manifold { "manifold" } else { "NOT manifold" },
            if r.consistently_oriented { "consistently oriented" } else { "inconsistently oriented" }
        ),
    ];
    for p in &r.problems {
        lines.push(format!("problem: {} × {}", p.kind.name().replace('_', " "), p.count));
    }
    Ok(lines.join("\n") + "\n")
}
