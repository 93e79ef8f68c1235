// The settings panel: one field per setting; a refused value shows why and changes nothing.
import { type Settings } from '../app/settings';

interface Field {
  key: keyof Settings;
  label: string;
  kind: 'number' | 'bool' | 'choice' | 'text';
  step?: number;
  choices?: string[];
  /** Empty input means null (e.g. distance = automatic). */
  nullable?: boolean;
}

const FIELDS: Field[] = [
  { key: 'heightM', label: 'Height (m)', kind: 'number', step: 0.01 },
  { key: 'weightKg', label: 'Weight (kg)', kind: 'number', step: 1 },
  { key: 'distanceM', label: 'Distance (m, empty = auto)', kind: 'number', step: 0.01, nullable: true },
  { key: 'upperBody', label: 'Upper bodies only', kind: 'bool' },
  { key: 'timestepMs', label: 'Sim α Δt0 (ms)', kind: 'number', step: 0.25 },
  { key: 'punchPeakSpeedMps', label: 'Punch peak speed (m/s)', kind: 'number', step: 0.5 },
  { key: 'mouseDepthM', label: 'Hand plane depth (m)', kind: 'number', step: 0.01 },
  { key: 'maxLagPerFrameMs', label: 'Max lag per frame (ms)', kind: 'number', step: 5 },
  { key: 'camera', label: 'Camera', kind: 'choice', choices: ['user', 'side', 'projector'] },
  { key: 'screenWidthM', label: 'Screen width (m)', kind: 'number', step: 0.01 },
  { key: 'screenHeightM', label: 'Screen height (m)', kind: 'number', step: 0.01 },
  { key: 'screenBottomM', label: 'Screen bottom above floor (m)', kind: 'number', step: 0.01 },
  { key: 'screenDistanceM', label: 'Eye to screen (m)', kind: 'number', step: 0.01 },
  { key: 'shadows', label: 'Shadows', kind: 'bool' },
  { key: 'overlay', label: 'Prediction overlay', kind: 'bool' },
  { key: 'predictionEnabled', label: 'VH reacts (prediction)', kind: 'bool' },
  { key: 'spontaneousAttacks', label: 'VH attacks on its own', kind: 'bool' },
  { key: 'triggerSpeedMps', label: 'Trigger speed (m/s)', kind: 'number', step: 0.1 },
  { key: 'triggerAngleRad', label: 'Trigger angle (rad)', kind: 'number', step: 0.01 },
  { key: 'triggerTimeToContactS', label: 'Trigger time to contact (s)', kind: 'number', step: 0.05 },
  { key: 'fitSamples', label: 'Fit samples N', kind: 'number', step: 1 },
  { key: 'fitDegree', label: 'Fit degree n', kind: 'number', step: 1 },
  { key: 'fitSampleIntervalS', label: 'Fit sample interval (s)', kind: 'number', step: 0.001 },
  { key: 'simBetaTimestepS', label: 'Sim β Δt1 (s)', kind: 'number', step: 0.0005 },
  { key: 'horizonS', label: 'Sim β horizon (s)', kind: 'number', step: 0.05 },
  { key: 'mediumWindowS', label: 'Medium-importance window (s)', kind: 'number', step: 0.01 },
  { key: 'dodgeS', label: 'Dodge s', kind: 'number', step: 0.1 },
  { key: 'dodgeU', label: 'Dodge u', kind: 'number', step: 0.1 },
  { key: 'dodgeMinDistanceM', label: 'Dodge min distance (m)', kind: 'number', step: 0.01 },
  { key: 'dodgeTimeShare', label: 'Dodge time share', kind: 'number', step: 0.05 },
  { key: 'dodgeBackShare', label: 'Dodge lean-away share', kind: 'number', step: 0.1 },
  { key: 'guardS', label: 'Guard s (0 < u < s < 1)', kind: 'number', step: 0.05 },
  { key: 'guardU', label: 'Guard u', kind: 'number', step: 0.05 },
  { key: 'attackProbabilityPer6ms', label: 'Attack probability / 6 ms', kind: 'number', step: 0.001 },
  { key: 'attackDurationS', label: 'Attack duration (s)', kind: 'number', step: 0.05 },
  { key: 'handKp', label: 'Hand kp (N/m)', kind: 'number', step: 100 },
  { key: 'handKd', label: 'Hand kd (N·s/m)', kind: 'number', step: 5 },
  { key: 'handMaxForceN', label: 'Hand force cap (N)', kind: 'number', step: 10 },
  { key: 'headKp', label: 'Head kp (N/m)', kind: 'number', step: 100 },
  { key: 'headKd', label: 'Head kd (N·s/m)', kind: 'number', step: 5 },
  { key: 'chestKp', label: 'Chest kp (N/m)', kind: 'number', step: 500 },
  { key: 'chestKd', label: 'Chest kd (N·s/m)', kind: 'number', step: 20 },
  { key: 'pelvisKp', label: 'Pelvis kp (N/m)', kind: 'number', step: 100 },
  { key: 'pelvisKd', label: 'Pelvis kd (N·s/m)', kind: 'number', step: 10 },
  { key: 'pelvisKr', label: 'Pelvis kr (N·m/rad)', kind: 'number', step: 10 },
  { key: 'pelvisKw', label: 'Pelvis kw (N·m·s/rad)', kind: 'number', step: 5 },
  { key: 'spidarBaudRate', label: 'SPIDAR-H baud rate', kind: 'number', step: 1 },
  { key: 'spidarUsbFilters', label: 'SPIDAR-H USB filters (vendor:product hex, empty = any)', kind: 'text' },
  { key: 'spidarMaxForceN', label: 'SPIDAR-H max force (N)', kind: 'number', step: 0.5 },
  { key: 'spidarForceRateHz', label: 'SPIDAR-H FORCE rate (Hz)', kind: 'number', step: 50 },
  { key: 'spidarTMinN', label: 'SPIDAR-H t_min (N)', kind: 'number', step: 0.1 },
  { key: 'spidarTMaxN', label: 'SPIDAR-H t_max (N)', kind: 'number', step: 1 },
  { key: 'spidarWatchdogMs', label: 'SPIDAR-H watchdog (ms)', kind: 'number', step: 10 },
  { key: 'spidarStateHz', label: 'SPIDAR-H STATE rate (Hz)', kind: 'number', step: 50 },
];

export function buildSettingsForm(form: HTMLFormElement, get: () => Settings, apply: (patch: Partial<Settings>) => void): () => void {
  form.replaceChildren();
  const hint = document.createElement('div');
  hint.className = 'hint';
  const inputs = new Map<keyof Settings, HTMLInputElement | HTMLSelectElement>();
  for (const f of FIELDS) {
    const label = document.createElement('label');
    label.textContent = f.label;
    let input: HTMLInputElement | HTMLSelectElement;
    if (f.kind === 'choice') {
      input = document.createElement('select');
      for (const c of f.choices ?? []) input.add(new Option(c, c));
    } else {
      input = document.createElement('input');
      input.type = f.kind === 'bool' ? 'checkbox' : f.kind === 'text' ? 'text' : 'number';
      if (f.step) input.step = String(f.step);
    }
    input.name = f.key;
    input.addEventListener('change', () => {
      const raw = input instanceof HTMLInputElement && input.type === 'checkbox' ? input.checked : input.value;
      const value = f.kind === 'number' ? (raw === '' && f.nullable ? null : Number(raw)) : raw;
      try {
        apply({ [f.key]: value } as Partial<Settings>);
        hint.textContent = '';
      } catch (e) {
        hint.textContent = (e as Error).message;
        refresh();
      }
    });
    label.appendChild(input);
    form.appendChild(label);
    inputs.set(f.key, input);
  }
  form.appendChild(hint);
  const refresh = () => {
    const s = get();
    for (const [key, input] of inputs) {
      const v = s[key];
      if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = Boolean(v);
      else input.value = v === null ? '' : String(v);
    }
  };
  refresh();
  return refresh;
}
