// The Surfaces lab's panels in a sentence each, with the part of the seed survey they show and the
// docs section with their mathematics. A panel's entry follows what it runs: its flow, and for
// MCF its Laplacian (one the lab has no sentence for gets the kernels' description).
import type { HelpEntry } from '../../app/lab';
import { CONFORMAL_CONSTRAINTS, LAPLACIAN, entry, type LaplacianName } from '../../generated/choices';
import { FLOWS, variantValue, type ParamValues } from './flows';
import type { PanelSpec } from './settings';

/** A panel's title: its flow and its variant ("conformal (spin transformations), no handle
 *  constraints"), with the lab-wide `cons` where the panel chose none. */
export function panelTitle(spec: PanelSpec, v: ParamValues = {}): string {
  const f = FLOWS[spec.flow];
  const name = variantValue(spec.flow, spec, v);
  const list = f.variant.field === 'laplacian' ? LAPLACIAN : CONFORMAL_CONSTRAINTS;
  return `${f.label}, ${entry(list, name)?.label ?? name}`;
}

/** What each constraint set shows (seed Figure 2). */
const CONSTRAINT_TEXT: Record<string, string> = {
  'conformal-no-handles': ' Without the handle constraints the periods around the handles are not kept closed: the spin transformation is no longer integrable, the Poisson solve leaves a misfit and the texture shears (seed Figure 2).',
  'conformal-no-projection': ' Without the {1, N} projection ρ̇ keeps its translation and uniform-scaling parts (the comparison of seed Figure 2 on a sphere).',
};

const MCF_TEXT: Partial<Record<LaplacianName, string>> = {
  umbrella: 'Implicit MCF with the umbrella operator, which assumes equal edges: vertices slide along the surface and an irregular mesh is distorted.',
  'scale-umbrella': 'Implicit MCF with the scale-dependent umbrella: it keeps the distribution of triangle sizes, with some sliding.',
  cotan: 'Implicit MCF with the cotan Laplacian, a true curvature flow: small features smooth away in place, independent of the triangulation.',
  'intrinsic-delaunay': 'Implicit MCF with the cotan Laplacian of the intrinsic Delaunay triangulation: non-negative weights, so the flow behaves on meshes with obtuse triangles.',
};

const MCF_DOC: Partial<Record<LaplacianName, string>> = { 'intrinsic-delaunay': 'intrinsic-delaunay.md#intrinsic-delaunay' };

export function panelHelp(spec: PanelSpec, v: ParamValues = {}): HelpEntry {
  if (spec.flow === 'mcf') {
    const lap = entry(LAPLACIAN, spec.laplacian);
    return {
      panel: `${FLOWS.mcf.label}, ${lap?.label ?? spec.laplacian}`,
      text: MCF_TEXT[spec.laplacian] ?? `Implicit MCF: ${lap?.description ?? spec.laplacian}`,
      seed: '§2, eq. (3) and the Figure 3 comparison',
      doc: MCF_DOC[spec.laplacian] ?? 'mcf.md#mcf-laplacians',
    };
  }
  if (spec.flow === 'explicit-mcf') {
    return {
      panel: panelTitle(spec, v),
      text: 'Explicit (forward Euler) MCF with the same Laplacian: its step is a fraction of the stable limit 2/λ_max(M⁻¹L), which shrinks like h², so in the same time it barely moves where implicit MCF takes large steps.',
      seed: '§2 and the Figure 3 comparison (explicit flows at their maximum stable step)',
      doc: 'mcf.md#mcf-explicit',
    };
  }
  const cons = variantValue(spec.flow, spec, v);
  return {
    panel: panelTitle(spec, v),
    text: `The conformal curvature flow by spin transformations: it lowers the Willmore energy in curvature space and keeps the triangles’ shapes (QC distortion near 1), at steps far beyond what MCF allows.${CONSTRAINT_TEXT[cons] ?? ''}`,
    seed: CONSTRAINT_TEXT[cons] ? '§2 (the conformal flow) and Figure 2' : '§2 (the conformal flow, μᵗ = μ⁰ − 2tH) and Figure 3',
    doc: CONSTRAINT_TEXT[cons] ? 'conformal.md#conformal-constraint-sets' : 'conformal.md#conformal-step',
  };
}
