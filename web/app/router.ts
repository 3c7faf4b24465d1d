// Hash routing: `#/curves` and `#/surfaces`, each optionally followed by `?key=value&…` (lab state).

export type LabName = 'curves' | 'surfaces';
export const LABS: readonly LabName[] = ['curves', 'surfaces'];
export const DEFAULT_LAB: LabName = 'curves';

export interface Route {
  lab: LabName;
  params: URLSearchParams;
}

/** Parse a location hash such as `#/surfaces?mesh=torus`. Unknown labs fall back to the default. */
export function parseHash(hash: string): Route {
  const body = hash.replace(/^#\/?/, '');
  const q = body.indexOf('?');
  const name = (q < 0 ? body : body.slice(0, q)).replace(/\/+$/, '');
  const params = new URLSearchParams(q < 0 ? '' : body.slice(q + 1));
  const lab = (LABS as readonly string[]).includes(name) ? (name as LabName) : DEFAULT_LAB;
  return { lab, params };
}

/** The hash for a route; parameters are omitted when empty. */
export function formatHash(route: Route): string {
  // Commas are legal in a fragment; keep lists such as ops=cotan,umbrella readable.
  const qs = route.params.toString().replace(/%2C/gi, ',');
  return `#/${route.lab}${qs ? `?${qs}` : ''}`;
}
