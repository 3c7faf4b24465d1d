// Registers the elements once (a second copy of the module on the page does nothing).
import { DecflowCurve } from './curve-element';
import { DecflowSurface } from './surface-element';

export function defineElements(registry: CustomElementRegistry = customElements): void {
  if (!registry.get('decflow-curve')) registry.define('decflow-curve', DecflowCurve);
  if (!registry.get('decflow-surface')) registry.define('decflow-surface', DecflowSurface);
}

declare global {
  interface HTMLElementTagNameMap {
    'decflow-curve': DecflowCurve;
    'decflow-surface': DecflowSurface;
  }
}
