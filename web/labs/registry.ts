// The labs of the app, in tab order: the one list that the router, the header's tabs and main.ts
// read (web/app/lab.ts has the contract). Adding a lab: its folder under web/labs/ with an index.ts
// exporting a LabModule, and one line here.
import type { AnyLabModule } from '../app/lab';
import { curvesLab } from './curves';
import { decLab } from './dec';
import { surfacesLab } from './surfaces';

export const LABS: readonly AnyLabModule[] = [curvesLab, surfacesLab, decLab];
