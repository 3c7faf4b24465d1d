// File input for CLI commands: read a file or fail with a message that names it.
import { readFileSync } from 'node:fs';
import { CliError, guard } from './wasm.mjs';

/** @param {string | undefined} path @param {string} what */
export function readInput(path, what) {
  if (!path) throw new CliError(`missing input: give the ${what} file`, 2);
  try {
    return readFileSync(path);
  } catch (e) {
    throw new CliError(`${path}: cannot read (${e.code ?? e.message})`);
  }
}

/** Load an OBJ mesh through the kernels; parse errors name the file and the line. */
export function loadMesh(k, path) {
  const bytes = readInput(path, 'OBJ mesh');
  try {
    return guard(k, 'reading the mesh', () => k.Mesh.fromObjBytes(bytes));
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
