// Hash routing: `#/<lab id>` for each lab of the registry (web/labs/registry.ts), optionally
// followed by `?key=value&…` (the lab's state in its URL vocabulary).
import { LABS } from '../labs/registry';

export type LabName = string;
/** The registry's lab ids, in tab order. */
export const LAB_IDS: readonly LabName[] = LABS.map((l) => l.id);
/** The lab a hash without a known lab opens: the registry's first. */
export const DEFAULT_LAB: LabName = LAB_IDS[0];

export interface Route {
  lab: LabName;
  params: URLSearchParams;
}

/** Parse a location hash such as `#/surfaces?mesh=torus`. Unknown labs fall back to the default. */
export function parseHash(hash: string, ids: readonly LabName[] = LAB_IDS): Route {
  const body = hash.replace(/^#\/?/, '');
  const q = body.indexOf('?');
  const name = (q < 0 ? body : body.slice(0, q)).replace(/\/+$/, '');
  const params = new URLSearchParams(q < 0 ? '' : body.slice(q + 1));
  const lab = ids.includes(name) ? name : (ids[0] ?? DEFAULT_LAB);
  return { lab, params };
}

/** The hash for a route; parameters are omitted when empty. */
export function formatHash(route: Route): string {
  // Commas and colons are legal in a fragment; keep lists such as ops=cotan,conformal:no-handles readable.
  const qs = route.params.toString().replace(/%2C/gi, ',').replace(/%3A/gi, ':');
  return `#/${route.lab}${qs ? `?${qs}` : ''}`;
}
