// `node scripts/wasm-profile.mjs FILE.wasm [--top N]`: where a wasm module's bytes are — the size of
// each section, and the code section per Rust crate and per function (from the `name` section;
// cargo's output under <target>/wasm32-unknown-unknown/<profile>/ has it, wasm-opt drops it). A
// look inside the bytes rows of the bench (scripts/bytes.mjs, docs/building.md#build-curves),
// without tools from outside the project (twiggy, wabt).
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';

/** Unsigned LEB128 at `pos`: [value, next position]. */
function leb(buf, pos) {
  let v = 0;
  let shift = 0;
  for (;;) {
    const b = buf[pos++];
    v += (b & 0x7f) * 2 ** shift;
    shift += 7;
    if (b < 0x80) return [v, pos];
  }
}

/** The sections of a module: [{id, name, start, end}] (name: a custom section's name). */
function sections(buf) {
  const out = [];
  let pos = 8;
  while (pos < buf.length) {
    const id = buf[pos];
    const [size, p] = leb(buf, pos + 1);
    let name = '';
    if (id === 0) {
      const [n, q] = leb(buf, p);
      name = buf.subarray(q, q + n).toString('utf8');
    }
    out.push({ id, name, start: p, end: p + size });
    pos = p + size;
  }
  return out;
}

const SECTION = ['custom', 'type', 'import', 'function', 'table', 'memory', 'global', 'export', 'start', 'element', 'code', 'data', 'datacount'];

/** Imported functions (they come first in the function index space). */
function importedFunctions(buf, s) {
  if (!s) return 0;
  let [n, pos] = leb(buf, s.start);
  let funcs = 0;
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 2; k++) {
      const [len, q] = leb(buf, pos);
      pos = q + len;
    }
    const kind = buf[pos++];
    if (kind === 0) {
      funcs++;
      pos = leb(buf, pos)[1];
    } else if (kind === 1) {
      pos++;
      const flags = buf[pos++];
      pos = leb(buf, pos)[1];
      if (flags & 1) pos = leb(buf, pos)[1];
    } else if (kind === 2) {
      const flags = buf[pos++];
      pos = leb(buf, pos)[1];
      if (flags & 1) pos = leb(buf, pos)[1];
    } else if (kind === 3) pos += 2;
    else pos = leb(buf, pos)[1]; // tag
  }
  return funcs;
}

/** Body sizes of the code section, by function index. */
function bodies(buf, s, first) {
  const out = new Map();
  let [n, pos] = leb(buf, s.start);
  for (let i = 0; i < n; i++) {
    const [size, q] = leb(buf, pos);
    out.set(first + i, size + (q - pos));
    pos = q + size;
  }
  return out;
}

/** Function names of the `name` section (subsection 1). */
function names(buf, s) {
  const out = new Map();
  if (!s) return out;
  let pos = leb(buf, s.start)[1] + 4; // skip the section's own name "name"
  while (pos < s.end) {
    const id = buf[pos];
    const [size, p] = leb(buf, pos + 1);
    if (id === 1) {
      let [n, q] = leb(buf, p);
      for (let i = 0; i < n; i++) {
        const [idx, r] = leb(buf, q);
        const [len, t] = leb(buf, r);
        out.set(idx, buf.subarray(t, t + len).toString('utf8'));
        q = t + len;
      }
    }
    pos = p + size;
  }
  return out;
}

/** A Rust symbol as a path: legacy-mangled (`_ZN4core3fmt5write17h…E`) → `core::fmt::write`;
 *  v0-mangled (`_RNv…Cs…_4core…`) → its first crate and the raw rest; others without their hash. */
export function demangle(sym) {
  const s0 = sym.replace(/\.llvm\.\d+$/, '');
  if (s0.startsWith('_ZN')) {
    const parts = [];
    let s = s0.slice(3);
    for (let d = /^(\d+)/.exec(s); d; d = /^(\d+)/.exec(s)) {
      const n = Number(d[1]);
      parts.push(s.slice(d[1].length, d[1].length + n));
      s = s.slice(d[1].length + n);
    }
    if (/^h[0-9a-f]{16}$/.test(parts.at(-1) ?? '')) parts.pop();
    return parts.join('::').replace(/(^|::)_(?=\$)/g, '$1').replace(/\$LT\$/g, '<').replace(/\$GT\$/g, '>').replace(/\$u20\$/g, ' ').replace(/\$C\$/g, ',')
      .replace(/\$RF\$/g, '&').replace(/\$BP\$/g, '*').replace(/\$u7b\$/g, '{').replace(/\$u7d\$/g, '}').replace(/\.\./g, '::');
  }
  if (s0.startsWith('_R')) {
    const m = /C[sr]?[0-9A-Za-z]*_(\d+)([A-Za-z_]\w*)/.exec(s0);
    if (m) return `${m[2].slice(0, Number(m[1]))}::{v0} ${s0}`;
  }
  return s0.replace(/::h[0-9a-f]{16}$/, '').replace(/^_</, '<');
}

/** The crate a function belongs to: the first path segment of its (demangled) name. */
export function crateOf(name) {
  const m = /^[<&\s]*(?:dyn |mut |impl )*([A-Za-z_][A-Za-z0-9_]*)/.exec(name);
  return m ? m[1] : '(unnamed)';
}

/** The profile of the module in `file`: sections, crates and functions by bytes. */
export function profile(file) {
  const buf = readFileSync(file);
  const secs = sections(buf);
  const code = secs.find((s) => s.id === 10);
  const fns = bodies(buf, code, importedFunctions(buf, secs.find((s) => s.id === 2)));
  const nm = names(buf, secs.find((s) => s.id === 0 && s.name === 'name'));
  const crates = new Map();
  const functions = [...fns].map(([i, size]) => {
    const name = nm.has(i) ? demangle(nm.get(i)) : `func[${i}]`;
    const c = nm.has(i) ? crateOf(name) : '(no names)';
    crates.set(c, (crates.get(c) ?? 0) + size);
    return { name, size };
  });
  return {
    raw: buf.length,
    gzip: gzipSync(buf, { level: 9 }).length,
    sections: secs.map((s) => ({ section: s.id === 0 ? `custom "${s.name}"` : SECTION[s.id] ?? `id ${s.id}`, bytes: s.end - s.start })),
    crates: [...crates].map(([crate, bytes]) => ({ crate, bytes })).sort((a, b) => b.bytes - a.bytes),
    functions: functions.sort((a, b) => b.size - a.size),
  };
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const file = process.argv[2];
  const top = Number(process.argv[process.argv.indexOf('--top') + 1]) || 25;
  if (!file) {
    console.error('usage: node scripts/wasm-profile.mjs FILE.wasm [--top N]');
    process.exit(2);
  }
  const p = profile(file);
  const kb = (n) => `${(n / 1000).toFixed(1)} kB`;
  console.log(`${file}: ${kb(p.raw)} raw, ${kb(p.gzip)} gzip -9`);
  console.log('\nsections:');
  for (const s of p.sections) console.log(`  ${kb(s.bytes).padStart(10)}  ${s.section}`);
  console.log('\ncode by crate:');
  for (const c of p.crates.slice(0, top)) console.log(`  ${kb(c.bytes).padStart(10)}  ${c.crate}`);
  console.log(`\nlargest ${top} functions:`);
  for (const f of p.functions.slice(0, top)) console.log(`  ${kb(f.size).padStart(10)}  ${f.name.slice(0, 150)}`);
}
