// File input for CLI commands: read a file or fail with a message that names it.
import { closeSync, openSync, readFileSync, readSync, statSync, writeFileSync } from 'node:fs';

/** Same limit as the kernels' OBJ reader (decflow_dec::obj::MAX_BYTES), checked before reading. */
export const MAX_INPUT_BYTES = 256 * 1024 * 1024;
import { CliError, guard, kernelMemory } from './wasm.mjs';

/** The size of the file at `path`, checked against the limit; errors name the file.
 * @param {string | undefined} path @param {string} what */
function inputSize(path, what) {
  if (!path) throw new CliError(`missing input: give the ${what} file`, 2);
  let size;
  try {
    size = statSync(path).size;
  } catch (e) {
    throw new CliError(`${path}: cannot read (${e.code ?? e.message})`);
  }
  if (size > MAX_INPUT_BYTES) {
    throw new CliError(`${path}: the file is ${Math.round(size / 2 ** 20)} MB; the limit is ${MAX_INPUT_BYTES / 2 ** 20} MB`);
  }
  return size;
}

/** @param {string | undefined} path @param {string} what */
export function readInput(path, what) {
  inputSize(path, what);
  try {
    return readFileSync(path);
  } catch (e) {
    throw new CliError(`${path}: cannot read (${e.code ?? e.message})`);
  }
}

/**
 * The `size` bytes of the file at `path` read straight into a new `ObjBuffer` in the kernels'
 * memory (no JS buffer of the file, no copy of it into WASM), or undefined when the file is no
 * longer `size` bytes long (then it is read whole, as `readInput` does). Errors as `readInput`'s.
 */
function readIntoKernels(k, path, size) {
  const memory = kernelMemory();
  if (!memory || !k.ObjBuffer) return undefined;
  const buf = new k.ObjBuffer(size);
  let whole = false;
  try {
    const fd = openSync(path, 'r');
    try {
      // the view is made after the allocation (which may grow the memory) and used before any other kernel call
      const view = new Uint8Array(memory.buffer, buf.ptr, size);
      let at = 0;
      for (let n = 1; at < size && n > 0; at += n) n = readSync(fd, view, at, size - at, at);
      whole = at === size && readSync(fd, new Uint8Array(1), 0, 1, size) === 0;
    } finally {
      closeSync(fd);
    }
  } catch (e) {
    buf.free();
    throw new CliError(`${path}: cannot read (${e.code ?? e.message})`);
  }
  if (whole) return buf;
  buf.free();
  return undefined;
}

/** Load an OBJ mesh through the kernels; parse errors name the file and the line. The file goes
 * straight into the kernels' memory (`readIntoKernels`). */
export function loadMesh(k, path) {
  const buf = readIntoKernels(k, path, inputSize(path, 'OBJ mesh'));
  const bytes = buf ? undefined : readInput(path, 'OBJ mesh');
  try {
    return guard(k, 'reading the mesh', () => (buf ? k.Mesh.fromObjBuffer(buf) : k.Mesh.fromObjBytes(bytes)));
  } catch (e) {
    throw new CliError(`${path}: ${e.message}`);
  }
}

/** Parse a JSON file; errors name the file. */
export function readJson(path, what) {
  const text = readInput(path, what).toString('utf8');
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new CliError(`${path}: not valid JSON (${e.message})`);
  }
}

/**
 * The texture coordinates of a loaded mesh (kept, bit for bit, when a flow's result is written), or
 * undefined when it has none. Call before `mesh.free()`.
 */
export function textureOf(mesh) {
  return mesh.hasUvs ? { texcoords: mesh.texcoords, corners: mesh.texcoordCorners } : undefined;
}

/**
 * Write positions and triangles as OBJ at full precision (the kernels' writer), with the input's
 * texture coordinates (`textureOf`) when given; errors name the file.
 */
export function writeObj(k, path, positions, faces, texture) {
  const text = k.objText(positions, faces, texture?.texcoords, texture?.corners);
  try {
    writeFileSync(path, text);
  } catch (e) {
    throw new CliError(`${path}: cannot write (${e.code ?? e.message})`);
  }
}
