// Mesh info panel (a <details>: its summary the mesh's title, and χ and the problem count when
// folded): V/E/F, χ, genus, Betti numbers, components, boundary loops, and the problems found,
// each with a button that highlights its simplices in the viewer.
import { PROBLEM_LABELS, type MeshInfo, type MeshProblem } from '../../wasm/mesh-info';
import { eulerText, genusUndefinedWhy, referencedVertices } from './counts';

export function renderInfoPanel(
  el: HTMLElement,
  title: string,
  info: MeshInfo,
  onHighlight: (p: MeshProblem | null) => void,
): void {
  el.replaceChildren();
  const h = document.createElement('h3');
  h.textContent = title;
  // the summary line: the title, and when folded the counts that matter at a glance
  const summary = document.createElement('summary');
  const brief = document.createElement('span');
  brief.className = 'info-brief';
  const n = info.problems.length;
  brief.textContent = `χ ${info.euler_characteristic}, ${n === 0 ? 'no problems' : `${n} problem${n === 1 ? '' : 's'}`}`;
  summary.append(h, brief);
  const dl = document.createElement('dl');
  const row = (k: string, v: string, key: string) => {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    dd.dataset.info = key;
    dl.append(dt, dd);
  };
  const ref = referencedVertices(info);
  row('V / E / F', `${ref} / ${info.edges} / ${info.faces}`, 'counts');
  if (ref !== info.vertices) row('all vertices', `${info.vertices} (${info.vertices - ref} in no face)`, 'all_vertices');
  row('χ = V − E + F', eulerText(info), 'euler');
  dl.lastElementChild!.setAttribute('title', 'χ counts the vertices that lie in a face');
  const why = genusUndefinedWhy(info);
  row('genus', why ? `— (${why})` : String(info.genus), 'genus');
  row('Betti β₀ β₁ β₂', info.betti.join(' '), 'betti');
  row('components', String(info.components), 'components');
  row('boundary loops', String(info.boundary_loops), 'boundary_loops');
  row('manifold', info.manifold ? 'yes' : 'no', 'manifold');
  row('oriented', info.consistently_oriented ? 'consistently' : 'no', 'oriented');
  el.append(summary, dl);
  const list = document.createElement('ul');
  list.className = 'problems';
  if (info.problems.length === 0) {
    const li = document.createElement('li');
    li.textContent = 'no problems found';
    li.className = 'ok';
    list.append(li);
  }
  for (const p of info.problems) {
    const li = document.createElement('li');
    li.dataset.problem = p.kind;
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = 'highlight';
    b.addEventListener('click', () => {
      const on = li.classList.toggle('active');
      list.querySelectorAll('li.active').forEach((x) => x !== li && x.classList.remove('active'));
      onHighlight(on ? p : null);
    });
    const span = document.createElement('span');
    span.textContent = `${p.count} ${PROBLEM_LABELS[p.kind] ?? p.kind.replace(/_/g, ' ')}`;
    li.append(span, b);
    list.append(li);
  }
  el.append(list);
  if (info.warnings > 0) {
    const w = document.createElement('p');
    w.textContent = `${info.warnings} OBJ line(s) ignored (unsupported statements)`;
    el.append(w);
  }
}

/** The info panel while `title`'s report is still being computed (a large file's diagnostics). */
export function renderInfoPending(el: HTMLElement, title: string): void {
  const h = document.createElement('h3');
  h.textContent = title;
  const summary = document.createElement('summary');
  summary.append(h);
  const p = document.createElement('p');
  p.className = 'info-pending';
  p.textContent = 'Checking the mesh (topology, genus, problems)…';
  el.replaceChildren(summary, p);
}
