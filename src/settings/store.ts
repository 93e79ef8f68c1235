// The page's settings, held once: a change is validated (patchSettings), handed to every consumer that
// subscribed, and saved. A consumer that refuses it (a model that will not build) puts everything back: the
// settings revert and every consumer sees the change undone.
import { patchSettings, saveSettings, type Settings } from './settings';

/** What changed: next and previous settings, and whether a key's value differs between them. */
export interface SettingsChange {
  next: Settings;
  previous: Settings;
  changed: (key: keyof Settings) => boolean;
  /** Any of these keys changed. */
  changedAny: (keys: ReadonlySet<string>) => boolean;
}

export type SettingsListener = (change: SettingsChange) => void;

function changeOf(next: Settings, previous: Settings): SettingsChange {
  const changed = (k: keyof Settings) => next[k] !== previous[k];
  return { next, previous, changed, changedAny: (keys) => [...keys].some((k) => changed(k as keyof Settings)) };
}

export class SettingsStore {
  private readonly listeners: SettingsListener[] = [];

  constructor(
    private current: Settings,
    private readonly storage: Pick<Storage, 'setItem'> | undefined,
  ) {}

  get value(): Settings {
    return this.current;
  }

  /** Call `listener` on every change, in subscription order. */
  subscribe(listener: SettingsListener): void {
    this.listeners.push(listener);
  }

  /** Apply a patch (or a whole set of settings); throws in words, changing nothing, if it is refused. */
  apply(patch: Partial<Settings>): void {
    const previous = this.current;
    const next = patchSettings(previous, patch);
    this.current = next;
    try {
      this.tell(changeOf(next, previous));
    } catch (e) {
      this.current = previous;
      this.tell(changeOf(previous, next));
      throw e;
    }
    saveSettings(this.storage, next);
  }

  private tell(change: SettingsChange): void {
    for (const l of this.listeners) l(change);
  }
}
