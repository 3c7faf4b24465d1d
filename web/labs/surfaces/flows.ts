// The surface flows as the Surfaces lab shows them: each of the kernels' flows (SURFACE_FLOW)
// describes, in one place, its parameter controls (name = URL key, label, range, default), how
// they become the kernels' options object, the step it takes and whether it picks a Laplacian.
// The controls (./controls) and the URL codec (./url) are generated from these descriptions.
import {
  CONFORMAL_CONSTRAINTS,
  EIGEN_METHOD,
  NORMALIZATION,
  SOLVER,
  SURFACE_FLOW,
  entry,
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

export interface FlowUi {
  name: SurfaceFlowName;
  /** The menu label (the kernels'). */
  label: string;
  /** Whether a panel of this flow also picks a Laplacian (the kernels' LAPLACIAN list). */
  usesLaplacian: boolean;
  /** Its parameters; the first is the step. */
  params: readonly ParamSpec[];
  /** The step's key (a number parameter; scale-free: multiples of the flow's time unit). */
  stepKey: string;
  /** Retry a refused step with the step halved (the kernels' `adaptive_default`). */
  adaptive: boolean;
  /** The kernels' options object for these values (and the panel's Laplacian). */
  options(v: ParamValues, laplacian: LaplacianName): FlowOptions;
}

const choices = (list: { readonly choices: readonly { readonly name: string; readonly label: string }[] }) =>
  list.choices.map((c) => ({ name: c.name, label: c.label }));
const flow = (name: SurfaceFlowName) => entry(SURFACE_FLOW, name);

/** Implicit mean curvature flow (docs/mcf.md#mcf-system): t in units of the Laplacian's time unit
 *  (h² or 1), the normalisation, the fixed-Laplacian variant, fixed boundary, the solver. */
const MCF: FlowUi = {
  name: 'mcf',
  label: flow('mcf')?.label ?? 'mean curvature flow',
  usesLaplacian: true,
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
  options: (v, laplacian) => ({
    flow: 'mcf',
    laplacian,
    normalize: v.norm as never,
    fixedLaplacian: v.fixed === true,
    fixBoundary: v.fixbd === true,
    solver: v.solver as never,
  }),
};

/** Conformal curvature flow (docs/conformal.md#conformal-step): τ in curvature space, the eigen
 *  method, the constraints on ρ̇ (docs/conformal.md#conformal-constraints). */
const CONFORMAL: FlowUi = {
  name: 'conformal',
  label: flow('conformal')?.label ?? 'conformal',
  usesLaplacian: false,
  stepKey: 'tau',
  adaptive: flow('conformal')?.adaptive_default ?? true,
  params: [
    { key: 'tau', kind: 'number', label: 'τ (conformal)', title: 'Conformal step τ in curvature space, in (0, 1); a refused step is retried with τ halved',
      default: flow('conformal')?.default_step ?? 0.5, min: 0.01, max: 0.99 },
    { key: 'eigen', kind: 'choice', label: 'eigen', title: 'How the smallest eigenvector of the Dirac operator is found', default: EIGEN_METHOD.default, choices: choices(EIGEN_METHOD) },
    { key: 'cons', kind: 'choice', label: 'constraints', title: 'Which constraints ρ̇ keeps: off {1, N} (no translation or uniform scaling) and, on handles, the period conditions; the others are for comparison (seed Figure 2)',
      default: CONFORMAL_CONSTRAINTS.default, choices: choices(CONFORMAL_CONSTRAINTS),
      // `cons=0` (constraints off) of earlier links: the closest set is no {1, N} projection
      aliases: { '0': 'conformal-no-projection', '1': CONFORMAL_CONSTRAINTS.default } },
  ],
  options: (v) => ({
    flow: 'conformal',
    eigen: { method: v.eigen as never },
    constraints: v.cons as never,
  }),
};

/** Explicit (forward Euler) MCF (docs/mcf.md#mcf-explicit): the step a fraction of the stable limit
 *  2/λ_max(M⁻¹L) (power iteration every step); MCF's normalisation, fixed-L and boundary settings. */
const EXPLICIT_MCF: FlowUi = {
  name: 'explicit-mcf',
  label: flow('explicit-mcf')?.label ?? 'explicit mean curvature flow',
  usesLaplacian: true,
  stepKey: 'frac',
  adaptive: flow('explicit-mcf')?.adaptive_default ?? false,
  params: [
    { key: 'frac', kind: 'number', label: 'fraction of t_max', title: 'Explicit MCF step as a fraction of its stable limit 2/λ_max(M⁻¹L); above 1 it blows up',
      default: flow('explicit-mcf')?.default_step ?? 0.9, min: 0.01, max: 2 },
  ],
  options: (v, laplacian) => ({
    flow: 'explicit-mcf',
    laplacian,
    normalize: v.norm as never,
    fixedLaplacian: v.fixed === true,
    fixBoundary: v.fixbd === true,
  }),
};

/** Every flow of the kernels' list, in its order (a flow the lab has no description for would be
 *  a build-time type error here). */
export const FLOWS: Record<SurfaceFlowName, FlowUi> = { mcf: MCF, conformal: CONFORMAL, 'explicit-mcf': EXPLICIT_MCF };
export const FLOW_NAMES: readonly SurfaceFlowName[] = SURFACE_FLOW.choices.map((c) => c.name);

/** Every parameter of every flow. */
export const ALL_PARAMS: readonly ParamSpec[] = FLOW_NAMES.flatMap((f) => FLOWS[f].params);

/** The default value of every parameter. */
export function defaultParams(): ParamValues {
  return Object.fromEntries(ALL_PARAMS.map((p) => [p.key, p.default]));
}
