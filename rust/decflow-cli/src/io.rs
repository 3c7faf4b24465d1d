//! Input and output shared by the commands: the JS CLI's file checks and messages.

use decflow_kernels::dec::diagnostics::report::SourceInfo;
use decflow_kernels::dec::obj::{self, TexCoords, MAX_BYTES};
use decflow_kernels::dec::TriangleMesh;
use std::io::Write;

/// A failure: the message (printed after `decflow: `), the exit code and what stdout gets first
/// (a flow's results up to the refused step).
pub struct CliError {
    pub message: String,
    pub code: i32,
    pub partial: String,
}

impl CliError {
    pub fn new(message: impl Into<String>) -> Self {
        CliError { message: message.into(), code: 1, partial: String::new() }
    }
    /// A usage error (exit code 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError { message: message.into(), code: 2, partial: String::new() }
    }
}

/// The input path, or the JS CLI's `missing input: give the WHAT file` (exit code 2).
pub fn input<'a>(path: &'a Option<String>, what: &str) -> Result<&'a str, CliError> {
    path.as_deref().ok_or_else(|| CliError::usage(format!("missing input: give the {what} file")))
}

/// The whole file, or the JS CLI's message naming it (size limit checked first).
pub fn read_input(path: &str) -> Result<Vec<u8>, CliError> {
    let meta = std::fs::metadata(path).map_err(|e| CliError::new(format!("{path}: cannot read ({})", code(&e))))?;
    if meta.len() as usize > MAX_BYTES {
        return Err(CliError::new(format!(
            "{path}: the file is {} MB; the limit is {} MB",
            (meta.len() as f64 / (1 << 20) as f64).round(),
            MAX_BYTES >> 20
        )));
    }
    std::fs::read(path).map_err(|e| CliError::new(format!("{path}: cannot read ({})", code(&e))))
}

/// Node's error code names for the common cases.
fn code(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "ENOENT".into(),
        std::io::ErrorKind::PermissionDenied => "EACCES".into(),
        _ if e.raw_os_error() == Some(21) => "EISDIR".into(),
        _ => e.to_string(),
    }
}

/// A loaded OBJ mesh.
pub struct Loaded {
    pub mesh: TriangleMesh,
    pub positions: Vec<[f64; 3]>,
    pub source: SourceInfo,
    /// The file's texture coordinates, kept bit for bit when a flow writes its result.
    pub tex: Option<TexCoords>,
}

/// Reads and parses an OBJ file; errors name the file and the line, as the JS CLI's `loadMesh`.
pub fn load_mesh(path: &str) -> Result<Loaded, CliError> {
    let bytes = read_input(path)?;
    let data = obj::read_obj(&bytes).map_err(|e| CliError::new(format!("{path}: {e}")))?;
    let source = SourceInfo::from_obj(&data);
    let (mesh, positions, tex) = data.into_mesh().map_err(|e| CliError::new(format!("{path}: {e}")))?;
    Ok(Loaded { mesh, positions, source, tex })
}

/// A JSON file; errors name the file (as the JS CLI's `readJson`).
pub fn read_json(path: &str) -> Result<serde_json::Value, CliError> {
    let bytes = read_input(path)?;
    serde_json::from_slice(&bytes).map_err(|e| CliError::new(format!("{path}: not valid JSON ({e})")))
}

/// `{"<key>": [numbers]}` from a JSON file; errors name the file, the key and the index (as the
/// JS CLI's `readValues`).
pub fn read_values(path: &str, key: &str) -> Result<Vec<f64>, CliError> {
    let j = read_json(path)?;
    let Some(list) = j.get(key).and_then(|v| v.as_array()) else {
        return Err(CliError::new(format!("{path}: expected {{\"{key}\": [numbers, ...]}}")));
    };
    list.iter()
        .enumerate()
        .map(|(i, v)| {
            v.as_f64().ok_or_else(|| CliError::new(format!("{path}: {key}[{i}] must be a finite number, got {v}")))
        })
        .collect()
}

/// Writes `text` to `path`; errors name the file.
pub fn write_file(path: &str, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text).map_err(|e| CliError::new(format!("{path}: cannot write ({})", code(&e))))
}

/// Writes positions and triangles as OBJ at full precision with the input's texture coordinates
/// (the kernels' writer, as the JS CLI's `writeObj`).
pub fn write_obj(
    path: &str,
    positions: &[[f64; 3]],
    faces: &[[u32; 3]],
    tex: Option<&TexCoords>,
) -> Result<(), CliError> {
    write_file(path, &obj::write_obj_textured(positions, faces, tex))
}

/// Writes the result to stdout; a closed pipe ends quietly.
pub fn print(text: &str) {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
        Err(e) => {
            eprintln!("decflow: cannot write stdout ({e})");
            std::process::exit(1);
        }
    }
}
