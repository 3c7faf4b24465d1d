// The Curves lab's UI state, in one place: where the curve comes from, the settings, play/pause and
// the page-level message. Everything else (panels, controls, URL) reads it and reacts to changes.
import { DEFAULT_SETTINGS, DEFAULT_SOURCE, type CurveSource, type Settings } from './settings';

export interface LabState {
  source: CurveSource;
  settings: Settings;
  playing: boolean;
  /** A message for the page (a degenerate stroke, a bad link), or undefined. */
  message?: string;
}

export type Listener = (state: LabState, prev: LabState) => void;

export interface Store {
  get(): LabState;
  set(patch: Partial<LabState>): void;
  setSettings(patch: Partial<Settings>): void;
  subscribe(l: Listener): void;
}

export function initialState(): LabState {
  return { source: DEFAULT_SOURCE, settings: { ...DEFAULT_SETTINGS }, playing: false };
}

export function createStore(init: LabState = initialState()): Store {
  let state = init;
  const listeners: Listener[] = [];
  const set = (patch: Partial<LabState>) => {
    const prev = state;
    state = { ...state, ...patch };
    for (const l of listeners) l(state, prev);
  };
  return {
    get: () => state,
    set,
    setSettings: (patch) => set({ settings: { ...state.settings, ...patch } }),
    subscribe: (l) => void listeners.push(l),
  };
}
