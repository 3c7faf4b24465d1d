// decflow preset [NAME] [--mesh-out mesh.obj] [--json]: the Surfaces lab's named experiments (the
// kernels' surface_preset list, rust/decflow-kernels/src/presets.rs; docs/flows.md#flows-figure-2):
// without NAME the list, with NAME what it expands to, the lab link and the CLI commands that run
// the same comparison; --mesh-out writes the preset's example mesh as an OBJ for those commands.
import { parseArgs } from '../args.mjs';
import { choices, describe, pick } from '../choices.mjs';
import { writeObj } from '../io.mjs';
import { guard, loadKernels } from '../wasm.mjs';

export function help(k) {
  return `usage: decflow preset [NAME] [--mesh-out mesh.obj] [--json]

The Surfaces lab's named experiments (#/surfaces?preset=NAME, <decflow-surface preset="NAME">):
${describe(k, 'surface_preset')}

With NAME: its mesh, panels (flow and variant), steps, colour and race budget, the lab link, and
the CLI commands that run the same flows (on the OBJ that --mesh-out writes).
JSON: {name, label, mesh, panels: [{flow, laplacian?, constraints?}], step, color, race_seconds, link, commands}.
`;
}

/** The CLI commands that run preset `p`'s panels on `obj`. */
function commands(p, obj) {
  if (p.race_seconds !== null) {
    const flows = p.panels.map((q) => (q.flow === 'mcf' ? q.laplacian : q.flow)).join(',');
    return [`decflow race ${obj} --seconds ${p.race_seconds} --flows ${flows} --json`];
  }
  return p.panels.map((q) => {
    if (q.flow === 'conformal') return `decflow conformal ${obj} --constraints ${q.constraints} --step ${p.step.conformal ?? 0.5} --steps 10 --json`;
    return `decflow ${q.flow} ${obj} --laplacian ${q.laplacian} --step ${p.step[q.flow] ?? 1} --steps 10 --json`;
  });
}

export async function run(argv, { out }) {
  const { flags, positional } = parseArgs(argv, { values: ['mesh-out'] });
  const k = await loadKernels();
  if (flags.help) return out(help(k)), 0;
  if (positional.length === 0) {
    const list = choices(k).surface_preset.choices.map(({ name, label }) => ({ name, label }));
    out(flags.json ? JSON.stringify(list) + '\n' : list.map((c) => `${c.name.padEnd(18)} ${c.label}`).join('\n') + '\n');
    return 0;
  }
  const chosen = pick(k, 'surface_preset', 'preset', positional[0]);
  const p = choices(k).surface_preset.choices.find((c) => c.name === chosen);
  const obj = flags['mesh-out'] ? String(flags['mesh-out']) : `${p.mesh}.obj`;
  if (flags['mesh-out']) {
    const data = guard(k, `building the example ${p.mesh}`, () => k.exampleSurface(p.mesh, undefined));
    try {
      writeObj(k, obj, data.positions, data.faces);
    } finally {
      data.free();
    }
  }
  const { name, label, mesh, panels, step, color, race_seconds } = p;
  const result = { name, label, mesh, panels, step, color, race_seconds, link: `#/surfaces?preset=${name}`, commands: commands(p, obj) };
  if (flags.json) out(JSON.stringify(result) + '\n');
  else {
    const variant = (q) => q.laplacian ?? q.constraints ?? '';
    out(`${label}\nmesh ${mesh}; panels ${panels.map((q) => `${q.flow}:${variant(q)}`).join(', ')}; colour ${color}` +
      `${race_seconds !== null ? `; race ${race_seconds} s` : ''}\nlab: ${result.link}\n${result.commands.join('\n')}\n`);
  }
  return 0;
}
