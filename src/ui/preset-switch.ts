// The panel's opponent switch (issue 24): a preset applies its bundle through the settings (validated, persisted);
// the switch shows the preset the settings hold, or "own settings" once one of its keys was set on its own.
import { presetOf, PRESETS, type PresetId } from '../settings/presets';
import type { Settings } from '../settings/settings';

export function wirePresetSwitch(
  doc: Document,
  settings: { get(): Settings; apply(patch: Partial<Settings>): void },
): () => void {
  const select = doc.getElementById('preset') as HTMLSelectElement | null;
  const show = () => {
    if (select) select.value = presetOf(settings.get()) ?? 'custom';
  };
  select?.addEventListener('change', () => {
    const bundle = PRESETS[select.value as PresetId] as Partial<Settings> | undefined;
    if (bundle) settings.apply(bundle);
  });
  show();
  return show;
}
