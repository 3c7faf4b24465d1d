// The surface flows as the Surfaces lab shows them: each of the kernels' flows (SURFACE_FLOW)
// describes, in one place, its parameter controls (name = URL key, label, range, default), how
// they become the kernels' options object, the step it takes and whether it picks a Laplacian.
// The controls (./controls) and the URL codec (./url) are generated from these descriptions.
import {
  CONFORMAL_CONSTRAINTS,
  EIGEN_METHOD,
  NORMALIZATION,
  SOLVER,
  LAPLACIAN,
  SURFACE_FLOW,
  entry,
  type ConformalConstraintsName,
  type LaplacianName,
  type SurfaceFlowName,
} from '../../generated/choices';
import type { FlowOptions } from '../../workers/surface-flow-protocol';

export type ParamValue = number | string | boolean;
/** The lab's flow parameters by URL key (every flow's; the keys are unique across flows). */
export type ParamValues = Record<string, ParamValue>;

interface ParamBase {
  /** URL key, settings key and (prefixed `surface-`) the control's DOM id. */
  key: string;
  label: string;
  /** The control's tooltip: what the parameter does. */
  title: string;
  /** The control's DOM id when not `surface-<key>`. */
  id?: string;
}
export interface NumberParam extends ParamBase {
  kind: 'number';
  default: number;
  /** Allowed range; values outside are clamped (and the page says so). */
  min: number;
  max: number;
}
export interface ChoiceParam extends ParamBase {
  kind: 'choice';
  default: string;
  choices: readonly { name: string; label: string }[];
  /** Older URL values still read, and the choice each stands for. */
  aliases?: Readonly<Record<string, string>>;
}
export interface FlagParam extends ParamBase {
  kind: 'flag';
  default: boolean;
}
export type ParamSpec = NumberParam | ChoiceParam | FlagParam;

/** A panel's own choice beside its flow (the variant): MCF's Laplacian or the conformal flow's
 *  constraint set, so two panels of one flow can differ (`ops=cotan,umbrella`,
 *  `ops=conformal:constrained,conformal:no-handles`). */
export interface VariantUi {
  /** Which PanelSpec field holds it. */
  field: 'laplacian' | 'constraints';
  /** The select's label ("Laplacian", "constraints"). */
  label: string;
  choices: readonly { name: string; label: string; aliases?: readonly string[] }[];
}

/** What a panel runs: its flow and its variant (./settings PanelSpec, repeated here so that this
 *  module needs no import from ./settings). */
export interface PanelVariant {
  laplacian: LaplacianName;
  /** The conformal flow's constraint set; undefined: the lab-wide `cons` parameter. */
  constraints?: ConformalConstraintsName;
}

export interface FlowUi {
  name: SurfaceFlowName;
  /** The menu label (the kernels'). */
  label: string;
  /** Whether a panel of this flow also picks a Laplacian (the kernels' LAPLACIAN list). */
  usesLaplacian: boolean;
  /** The panel-level choice of this flow. */
  variant: VariantUi;
  /** Its parameters; the first is the step. */
  params: readonly ParamSpec[];
  /** The step's key (a number parameter; scale-free: multiples of the flow's time unit). */
  stepKey: string;
  /** Retry a refused step with the step halved (the kernels' `adaptive_default`). */
  adaptive: boolean;
  /** The kernels' options object for these values and the panel's variant. */
  options(v: ParamValues, panel: PanelVariant): FlowOptions;
  /** The panel's entry of the race (seed Figure 3; the kernels' RaceFlow / `decflow race
   *  --flows`): a Laplacian's name for implicit MCF, else the flow's name. */
  raceEntry(panel: PanelVariant): string;
}

const choices = (list: { readonly choices: readonly { readonly name: string; readonly label: string; readonly aliases?: readonly string[] }[] }) =>
  list.choices.map((c) => ({ name: c.name, label: c.label, ...(c.aliases ? { aliases: c.aliases } : {}) }));
const LAPLACIAN_VARIANT: VariantUi = { field: 'laplacian', label: 'Laplacian', choices: choices(LAPLACIAN) };
const flow = (name: SurfaceFlowName) => entry(SURFACE_FLOW, name);

/** Implicit mean curvature flow (docs/mcf.md#mcf-system): t in units of the Laplacian's time unit
 *  (h² or 1), the normalisation, the fixed-Laplacian variant, fixed boundary, the solver. */
const MCF: FlowUi = {
  name: 'mcf',
  label: flow('mcf')?.label ?? 'mean curvature flow',
  usesLaplacian: true,
  variant: LAPLACIAN_VARIANT,
  stepKey: 't',
  adaptive: flow('mcf')?.adaptive_default ?? false,
  params: [
    { key: 't', kind: 'number', label: 't / h²', title: 'MCF time step, in units of h² (the mean squared edge length; of 1 for the umbrella)',
      default: flow('mcf')?.default_step ?? 1, min: 0.001, max: 1000 },
    { key: 'norm', id: 'surface-normalize', kind: 'choice', label: 'normalise', title: 'What MCF restores after each step', default: 'volume', choices: choices(NORMALIZATION) },
    { key: 'fixed', kind: 'flag', label: 'fixed L', title: 'Keep the Laplacian of the input mesh (the linear flow)', default: false },
    { key: 'fixbd', kind: 'flag', label: 'fix boundary', title: 'Hold the boundary vertices in place', default: false },
    { key: 'solver', kind: 'choice', label: 'solver', title: 'The linear solver of each MCF step', default: SOLVER.default, choices: choices(SOLVER) },
  ],
  options: (v, { laplacian }) => ({
    flow: 'mcf',
    laplacian,
    normalize: v.norm as never,
    fixedLaplacian: v.fixed === true,
    fixBoundary: v.fixbd === true,
    solver: v.solver as never,
  }),
  raceEntry: (p) => p.laplacian,
};

/** Conformal curvature flow (docs/conformal.md#conformal-step): τ in curvature space, the eigen
 *  method, the constraints on ρ̇ (docs/conformal.md#conformal-constraints). */
const CONFORMAL: FlowUi = {
  name: 'conformal',
  label: flow('conformal')?.label ?? 'conformal',
  usesLaplacian: false,
  variant: { field: 'constraints', label: 'constraints', choices: choices(CONFORMAL_CONSTRAINTS) },
  stepKey: 'tau',
  adaptive: flow('conformal')?.adaptive_default ?? true,
  params: [
    { key: 'tau', kind: 'number', label: 'τ (conformal)', title: 'Conformal step τ in curvature space, in (0, 1); a refused step is retried with τ halved',
      default: flow('conformal')?.default_step ?? 0.5, min: 0.01, max: 0.99 },
    { key: 'eigen', kind: 'choice', label: 'eigen', title: 'How the smallest eigenvector of the Dirac operator is found', default: EIGEN_METHOD.default, choices: choices(EIGEN_METHOD) },
    { key: 'cons', kind: 'choice', label: 'default constraints', title: 'Which constraints ρ̇ keeps (for the conformal panels that choose none in their header): off {1, N} (no translation or uniform scaling) and, on handles, the period conditions; the others are for comparison (seed Figure 2)',
      default: CONFORMAL_CONSTRAINTS.default, choices: choices(CONFORMAL_CONSTRAINTS),
      // `cons=0` (constraints off) of earlier links: the closest set is no {1, N} projection
      aliases: { '0': 'conformal-no-projection', '1': CONFORMAL_CONSTRAINTS.default } },
  ],
  options: (v, panel) => ({
    flow: 'conformal',
    eigen: { method: v.eigen as never },
    constraints: panel.constraints ?? (v.cons as ConformalConstraintsName),
  }),
  raceEntry: () => 'conformal',
};

/** Explicit (forward Euler) MCF (docs/mcf.md#mcf-explicit): the step a fraction of the stable limit
 *  2/λ_max(M⁻¹L) (power iteration every step); MCF's normalisation, fixed-L and boundary settings. */
const EXPLICIT_MCF: FlowUi = {
  name: 'explicit-mcf',
  label: flow('explicit-mcf')?.label ?? 'explicit mean curvature flow',
  usesLaplacian: true,
  variant: LAPLACIAN_VARIANT,
  stepKey: 'frac',
  adaptive: flow('explicit-mcf')?.adaptive_default ?? false,
  params: [
    { key: 'frac', kind: 'number', label: 'fraction of t_max', title: 'Explicit MCF step as a fraction of its stable limit 2/λ_max(M⁻¹L); above 1 it blows up',
      default: flow('explicit-mcf')?.default_step ?? 0.9, min: 0.01, max: 2 },
  ],
  options: (v, { laplacian }) => ({
    flow: 'explicit-mcf',
    laplacian,
    normalize: v.norm as never,
    fixedLaplacian: v.fixed === true,
    fixBoundary: v.fixbd === true,
  }),
  raceEntry: (p) => `explicit-mcf:${p.laplacian}`,
};

/** Every flow of the kernels' list, in its order (a flow the lab has no description for would be
 *  a build-time type error here). */
export const FLOWS: Record<SurfaceFlowName, FlowUi> = { mcf: MCF, conformal: CONFORMAL, 'explicit-mcf': EXPLICIT_MCF };
export const FLOW_NAMES: readonly SurfaceFlowName[] = SURFACE_FLOW.choices.map((c) => c.name);

/** The variant's value of `panel` for `flow`: its Laplacian, or its constraint set (the lab-wide
 *  `cons` when the panel gives none). */
export function variantValue(flow: SurfaceFlowName, panel: PanelVariant, v: ParamValues): string {
  return FLOWS[flow].variant.field === 'laplacian' ? panel.laplacian : (panel.constraints ?? String(v.cons ?? CONFORMAL_CONSTRAINTS.default));
}

/** The name of `token` among `variant`'s choices (a name or an alias), or undefined. */
export function variantName(variant: VariantUi, token: string): string | undefined {
  return variant.choices.find((c) => c.name === token || c.aliases?.includes(token))?.name;
}

/** Every parameter of every flow. */
export const ALL_PARAMS: readonly ParamSpec[] = FLOW_NAMES.flatMap((f) => FLOWS[f].params);

/** The default value of every parameter. */
export function defaultParams(): ParamValues {
  return Object.fromEntries(ALL_PARAMS.map((p) => [p.key, p.default]));
}
