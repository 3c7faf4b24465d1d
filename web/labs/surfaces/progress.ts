// Progress while a large mesh is built or read and the flows are set up on it: a bar saying what is
// happening, over the panels — how much of a file has been read, then indeterminate while it is
// parsed (in a worker) and the flows are set up (in theirs). An example is built on the main
// thread, so the bar is first given a frame to be painted. Only work large enough to be noticed gets it (a small mesh loads at once,
// without a flash).
import './progress.css';

/** Examples with at least this many vertices (at the chosen resolution), and OBJ files of at least
 *  this many bytes, show the progress bar. */
export const LARGE_VERTICES = 20_000;
export const LARGE_BYTES = 1_000_000;

/** Resolves once the browser has had a chance to paint (or after 100 ms in a hidden page). */
export const painted = () =>
  new Promise<void>((resolve) => {
    requestAnimationFrame(() => setTimeout(resolve, 0));
    setTimeout(resolve, 100);
  });

export class Progress {
  readonly el = document.createElement('div');
  private readonly text = document.createElement('span');
  private readonly bar = document.createElement('progress');
  private running = 0;

  constructor() {
    this.el.className = 'load-progress';
    this.el.setAttribute('role', 'status');
    this.el.setAttribute('aria-live', 'polite');
    this.el.hidden = true;
    this.bar.setAttribute('aria-label', 'loading'); // no value: indeterminate
    this.el.append(this.bar, this.text);
  }

  /** Show `text` while `work` runs (after a paint); hidden again when the last such work ends. */
  async during<T>(text: string, work: () => Promise<T>): Promise<T> {
    this.running++;
    this.say(text);
    this.el.hidden = false;
    this.el.closest<HTMLElement>('.surfaces-lab')?.setAttribute('aria-busy', 'true');
    try {
      await painted();
      return await work();
    } finally {
      if (--this.running === 0) {
        this.el.hidden = true;
        this.el.closest<HTMLElement>('.surfaces-lab')?.removeAttribute('aria-busy');
      }
    }
  }

  /** Say what the work is doing now: `fraction` (0 to 1) of it done, or undefined when that is
   *  not known (the bar is then indeterminate). */
  say(text: string, fraction?: number): void {
    this.text.textContent = text;
    if (fraction === undefined) this.bar.removeAttribute('value');
    else this.bar.value = Math.min(1, Math.max(0, fraction));
  }
}
