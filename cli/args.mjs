// A small argument parser: `command positional... --flag value --switch`. Kept dependency-free so the
// CLI starts fast; every command declares its flags, and unknown flags are errors.
import { CliError } from './wasm.mjs';

/**
 * @param {string[]} argv
 * @param {{ values?: string[], switches?: string[] }} spec flags that take a value / that do not
 */
export function parseArgs(argv, spec) {
  const values = new Set(spec.values ?? []);
  const switches = new Set([...(spec.switches ?? []), 'json', 'help']);
  /** @type {Record<string, string | boolean>} */
  const flags = {};
  const positional = [];
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '-h') { flags.help = true; continue; }
    if (!a.startsWith('--')) { positional.push(a); continue; }
    const eq = a.indexOf('=');
    const name = a.slice(2, eq < 0 ? undefined : eq);
    if (switches.has(name)) {
      if (eq >= 0) throw new CliError(`--${name} takes no value`);
      flags[name] = true;
    } else if (values.has(name)) {
      const v = eq >= 0 ? a.slice(eq + 1) : argv[++i];
      if (v === undefined || (eq < 0 && v.startsWith('--'))) throw new CliError(`--${name} needs a value`);
      flags[name] = v;
    } else {
      throw new CliError(`unknown option --${name}`);
    }
  }
  return { flags, positional };
}
