// Curves lab (shell): the panel that the curve flows fill in.
import type { Kernels } from '../../wasm/kernels';

export interface CurvesLab {
  show(): void;
}

export function createCurvesLab(root: HTMLElement, _kernels: Kernels): CurvesLab {
  const title = document.createElement('h2');
  title.textContent = 'Curves';
  const hint = document.createElement('p');
  hint.textContent = 'Draw a closed curve and compare the positions flow with the isometric flows in curvature space.';
  root.append(title, hint);
  return { show() {} };
}
