// The Surfaces lab's runner: every panel steps in lockstep (one step each, then the next frame),
// while playing; Step runs one, Cancel stops a long step in every panel. Play stops by itself once
// no panel can go on (each failed or converged). In race mode (settings.race; seed Figure 3,
// docs/flows.md#flows-race-lab) Play starts the race instead: every panel from the input for the
// same budget, each at its own pace; pausing stops the race, playing again replays it.
import type { FlowPanel } from './flow-panel';
import type { SurfaceStore } from './state';

export class Runner {
  private looping = false;
  private racing = false;

  constructor(
    private readonly store: SurfaceStore,
    private readonly panels: () => readonly FlowPanel[],
    /** Called after every round of steps (the views follow the mesh). */
    private readonly stepped: () => void = () => {},
  ) {
    store.subscribe((s, prev) => {
      if (s.playing && !prev.playing) void (s.settings.race !== undefined ? this.race(s.settings.race) : this.loop());
      else if (!s.playing && prev.playing && this.racing) this.panels().forEach((p) => void p.cancel(s.settings.params));
    });
  }

  /** One step in every panel that can go on. */
  stepAll(): Promise<unknown> {
    const s = this.store.get().settings;
    return Promise.all(this.panels().map((p) => p.run(s.params, 1, s.colorMap))).then(() => this.stepped());
  }

  /** The race: every panel at once, then play ends. */
  private async race(seconds: number): Promise<void> {
    if (this.racing) return;
    this.racing = true;
    const s = this.store.get().settings;
    const follow = setInterval(() => this.stepped(), 250);
    try {
      await Promise.all(this.panels().map((p) => p.race(s.params, seconds, s.colorMap)));
    } finally {
      clearInterval(follow);
      this.racing = false;
      this.stepped();
      this.store.set({ playing: false });
    }
  }

  private async loop(): Promise<void> {
    if (this.looping) return;
    this.looping = true;
    try {
      while (this.store.get().playing) {
        await this.stepAll();
        if (this.panels().every((p) => p.state === 'failed' || p.state === 'converged')) this.store.set({ playing: false });
        await new Promise((r) => requestAnimationFrame(r));
      }
    } finally {
      this.looping = false;
    }
  }
}
