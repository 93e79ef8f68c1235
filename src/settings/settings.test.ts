import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { settingsDocs, SETTINGS_DOC_PATH } from '../../tools/settings-docs';
import { validateValue } from '../schema/param';
import {
  controlGainsOf,
  DEFAULT_SETTINGS,
  exportSettings,
  importSettings,
  loadSettings,
  MIND_KEYS,
  mindParamsOf,
  patchSettings,
  saveSettings,
  SCENE_KEYS,
  SETTINGS_SCHEMA,
  SettingsError,
  SETTINGS_TEXT,
  SPIDAR_KEYS,
  spidarSettingsOf,
  type Settings,
} from './settings';

/** DEFAULT_SETTINGS before the schema (src/app/settings.ts, mind/params.ts, control/gains.ts at 2820995). */
const PRE_SCHEMA_DEFAULTS = {
  language: 'auto',
  hud: 'visitor',
  // Added with the approach trigger, the reach model, re-prediction and the ensemble.
  triggerMode: 'approach',
  threatMarginM: 0.05,
  threatHorizonS: 0.5,
  approachMinSpeedMps: 0.3,
  repredictIntervalS: 0.01,
  // Added with the repertoire (step back, parry).
  repertoire: 'full',
  stepBackM: 0.2,
  parryMinTimeS: 0.12,
  parrySweepM: 0.1,
  reactionDelayS: 0,
  extrapolation: 'reach',
  ensembleSize: 1,
  braceOnBlock: true,
  triggerSpeedMps: 2,
  triggerAngleRad: Math.PI / 8,
  triggerTimeToContactS: 0.5,
  fitSamples: 10,
  fitDegree: 1,
  fitSampleIntervalS: 0.006,
  simBetaTimestepS: 0.004,
  horizonS: 0.5,
  mediumWindowS: 0.15,
  dodgeS: 0.5,
  dodgeU: 1.5,
  dodgeMinDistanceM: 0.25,
  dodgeTimeShare: 0.5,
  dodgeMinDurationS: 0.1,
  dodgeFollowShare: 0.5,
  dodgeBackShare: 0.5,
  guardS: 0.6,
  guardU: 0.4,
  guardMinDurationS: 0.05,
  reachHoldS: 0.2,
  attackProbabilityPer6ms: 0.004,
  attackWindupS: 0.2,
  attackDurationS: 0.5,
  attackTargetJitterM: 0.04,
  attackDurationJitterS: 0.1,
  attackSwitchProbability: 0.25,
  attackStopContactN: 30,
  reachAbandonContactN: 100,
  predictionEnabled: true,
  spontaneousAttacks: true,
  predictionLatencyS: 0.01,
  predictionDeadlineMs: 20,
  modelledStepCostUs: 0,
  pelvisKp: 3000,
  pelvisKd: 300,
  pelvisKr: 600,
  pelvisKw: 40,
  handKp: 4000,
  handKd: 120,
  // Human-scale strength (docs/body-strength.md); 350 N before.
  handMaxForceN: 250,
  headKp: 4000,
  headKd: 180,
  chestKp: 15000,
  chestKd: 700,
  heightM: 1.7,
  weightKg: 65,
  distanceM: null,
  upperBody: false,
  // Issue 12: the VH on its own motors by default; the pelvis hold is paper mode.
  vhControl: 'torque',
  timestepMs: 1,
  punchPeakSpeedMps: 5,
  mouseDepthM: 0.35,
  activeHand: 'right',
  maxLagPerFrameMs: 100,
  maxPredictionHoldMs: 250,
  timeScale: 1,
  camera: 'user',
  display: 'figure',
  screenWidthM: 2,
  screenHeightM: 1.125,
  screenBottomM: 0.65,
  screenDistanceM: 0.8,
  shadows: true,
  adaptiveQuality: true,
  frameBudgetMs: 25,
  overlay: true,
  spidarBaudRate: 921600,
  spidarUsbFilters: '',
  spidarMaxForceN: 4,
  spidarForceRateHz: 500,
  spidarTMinN: 0.5,
  spidarTMaxN: 20,
  spidarWatchdogMs: 100,
  spidarStateHz: 500,
};

const refusal = (patch: Record<string, unknown>): string => {
  try {
    patchSettings(DEFAULT_SETTINGS, patch);
  } catch (e) {
    expect(e).toBeInstanceOf(SettingsError);
    return (e as Error).message;
  }
  throw new Error(`accepted ${JSON.stringify(patch)}`);
};

describe('settings schema', () => {
  it('keeps every default of before the schema, and those added since', () => {
    expect(DEFAULT_SETTINGS).toStrictEqual(PRE_SCHEMA_DEFAULTS);
  });

  it('gives every number a finite range that holds its default', () => {
    for (const s of SETTINGS_SCHEMA) {
      if (s.kind !== 'number' && s.kind !== 'integer' && s.kind !== 'nullable number') continue;
      const [lo, hi] = s.range;
      expect(Number.isFinite(lo) && Number.isFinite(hi) && lo <= hi, s.key).toBe(true);
      if (s.default !== null) expect(s.default >= lo && s.default <= hi, s.key).toBe(true);
      expect(validateValue(s, s.default), s.key).toBeUndefined();
    }
    expect(() => patchSettings(DEFAULT_SETTINGS, { ...DEFAULT_SETTINGS })).not.toThrow();
  });

  it('derives the rebuild sets of before the schema', () => {
    const gains = ['pelvisKp', 'pelvisKd', 'pelvisKr', 'pelvisKw', 'handKp', 'handKd', 'handMaxForceN'];
    const scene = [
      'heightM',
      'weightKg',
      'distanceM',
      'upperBody',
      'vhControl',
      'timestepMs',
      'simBetaTimestepS',
      ...gains,
    ];
    expect([...SCENE_KEYS].sort()).toEqual([...scene, 'headKp', 'headKd', 'chestKp', 'chestKd'].sort());
    expect([...MIND_KEYS].sort()).toEqual(Object.keys(mindParamsOf(DEFAULT_SETTINGS)).sort());
    expect([...SPIDAR_KEYS].sort()).toEqual(
      Object.keys(DEFAULT_SETTINGS)
        .filter((k) => k.startsWith('spidar'))
        .sort(),
    );
  });

  it('derives the value types from the specs', () => {
    // @ts-expect-error: not one of the camera's choices
    const camera: Settings['camera'] = 'top';
    // @ts-expect-error: a number setting
    const height: Settings['heightM'] = '1.7';
    expect([camera, height]).toHaveLength(2);
  });

  it('writes docs/settings.md from the schema (npx tsx tools/settings-docs.ts)', () => {
    expect(readFileSync(SETTINGS_DOC_PATH, 'utf8')).toBe(settingsDocs());
  });
});

describe('refused values', () => {
  it('name the label, the range with its unit, and what was typed', () => {
    expect(refusal({ heightM: -1 })).toBe('heightM: Height must be 1.2–2.2 m; got -1');
    expect(refusal({ heightM: 'tall' })).toBe('heightM: Height must be 1.2–2.2 m; got "tall"');
    expect(refusal({ heightM: '' })).toBe('heightM: Height must be 1.2–2.2 m; got nothing (an empty field)');
    expect(refusal({ distanceM: 5 })).toBe('distanceM: Distance must be 0.4–2 m, or empty for auto (null); got 5');
    expect(refusal({ spidarBaudRate: 9600.5 })).toMatch(/a whole number, 1200–4000000 baud; got 9600.5/);
    expect(refusal({ camera: 'top' })).toMatch(/Camera must be one of user, side, projector; got "top"/);
    expect(refusal({ upperBody: 'yes' })).toMatch(/must be true or false; got "yes"/);
  });

  it('report NaN and infinities as such', () => {
    expect(refusal({ timestepMs: Number.NaN })).toMatch(/timestepMs: Sim α Δt0 .* ms; got NaN$/);
    expect(refusal({ chestKd: Number.POSITIVE_INFINITY })).toMatch(/chestKd: .*got Infinity$/);
  });

  it('refuse unknown keys and __proto__, changing nothing', () => {
    expect(refusal({ heigth: 1.8 })).toBe('heigth: there is no setting "heigth"');
    expect(refusal({ constructor: 1 })).toBe('constructor: there is no setting "constructor"');
    const proto = JSON.parse('{"__proto__": {"heightM": 2}, "weightKg": 70}') as Record<string, unknown>;
    expect(refusal(proto)).toBe('__proto__: there is no setting "__proto__"');
    expect(Object.getPrototypeOf(DEFAULT_SETTINGS)).toBe(Object.prototype);
    expect(DEFAULT_SETTINGS.weightKg).toBe(65);
  });

  it('are checked all first: one bad key and nothing changes', () => {
    expect(patchSettings(DEFAULT_SETTINGS, { heightM: 1.8 }).heightM).toBe(1.8);
    expect(() => patchSettings(DEFAULT_SETTINGS, { heightM: 1.8, weightKg: -3 })).toThrow(/weightKg/);
    expect(patchSettings(DEFAULT_SETTINGS, { distanceM: null }).distanceM).toBeNull();
    expect(patchSettings(DEFAULT_SETTINGS, { distanceM: 0.9 }).distanceM).toBe(0.9);
  });

  it('include the paper’s constraints between parameters, naming the values', () => {
    expect(refusal({ guardU: 0.7 })).toMatch(/guard u must be below s .*; got Guard u = 0.7, Guard s = 0.6$/);
    expect(patchSettings(DEFAULT_SETTINGS, { guardS: 0.3, guardU: 0.2 }).guardU).toBe(0.2);
    expect(refusal({ fitDegree: 4, fitSamples: 3 })).toMatch(/n < N/);
    expect(refusal({ attackDurationS: 0.1, attackDurationJitterS: 0.2 })).toMatch(/exceed its jitter/);
  });
});

describe('controller gain settings', () => {
  it('are bounded, checked for step stability, and reach the controllers', () => {
    expect(refusal({ handKp: -1 })).toBe('handKp: Hand kp must be 1–100000 N/m; got -1');
    expect(refusal({ headKp: 2e6 })).toMatch(/100000/);
    expect(refusal({ handKd: 5000 })).toMatch(/0–750 N·s\/m; got 5000/);
    // Defaults stay stable at every Δt0 the settings allow; a stiff hand damper does not at 5 ms.
    for (const timestepMs of [0.25, 1, 2, 5]) {
      expect(patchSettings(DEFAULT_SETTINGS, { timestepMs }).timestepMs).toBe(timestepMs);
    }
    expect(refusal({ handKd: 700, timestepMs: 5 })).toMatch(/hand PD must keep .* below 4/);
    const s = patchSettings(DEFAULT_SETTINGS, { handKp: 3000, pelvisKw: 0 });
    expect(controlGainsOf(s).hand.kp).toBe(3000);
    expect(controlGainsOf(s).pelvis.kw).toBe(0);
    expect(controlGainsOf(DEFAULT_SETTINGS).chest).toEqual({ kp: 15000, kd: 700, kr: 0, kw: 0, maxForceN: 2000 });
  });
});

describe('SPIDAR-H settings', () => {
  it('default to the original’s 4 N and a FORCE rate of at least 250 Hz, and are validated', () => {
    expect(spidarSettingsOf(DEFAULT_SETTINGS)).toMatchObject({ maxForceN: 4, tMinN: 0.5, tMaxN: 20, watchdogMs: 100 });
    expect(refusal({ spidarForceRateHz: 100 })).toMatch(/spidarForceRateHz/);
    expect(refusal({ spidarTMinN: 3, spidarTMaxN: 2 })).toMatch(/t_min must be below t_max/);
    expect(refusal({ spidarWatchdogMs: 10, spidarForceRateHz: 250 })).toMatch(/4 FORCE periods/);
    expect(refusal({ spidarUsbFilters: 'stm32' })).toMatch(/not a USB filter.*; got "stm32"/);
    const filters = '0483:5740, 2e8a';
    expect(patchSettings(DEFAULT_SETTINGS, { spidarUsbFilters: filters }).spidarUsbFilters).toBe(filters);
  });
});

describe('persistence, export and import', () => {
  const memory = () => {
    const store = new Map<string, string>();
    const getItem = (k: string) => store.get(k) ?? null;
    return { store, getItem, setItem: (k: string, v: string) => void store.set(k, v) };
  };

  it('persist under rvh.settings.v1, and ignore stored keys that no longer validate', () => {
    const storage = memory();
    saveSettings(storage, { ...DEFAULT_SETTINGS, weightKg: 72 });
    expect([...storage.store.keys()]).toEqual(['rvh.settings.v1']);
    expect(loadSettings(storage)).toEqual({ settings: { ...DEFAULT_SETTINGS, weightKg: 72 } });
    storage.setItem('rvh.settings.v1', JSON.stringify({ weightKg: 9999, heightM: 1.75, retired: 1 }));
    const loaded = loadSettings(storage);
    expect(loaded.settings).toEqual({ ...DEFAULT_SETTINGS, heightM: 1.75 });
    expect(loaded.warning).toEqual({
      en: 'Stored settings no longer valid, back to their defaults: Weight, retired.',
      ja: '保存された設定のうち次のものは使えなくなったため、初期値に戻しました：体重、retired。',
    });
    storage.setItem('rvh.settings.v1', '{not json');
    expect(loadSettings(storage)).toEqual({ settings: DEFAULT_SETTINGS, warning: SETTINGS_TEXT.unreadable });
    expect(loadSettings(undefined).settings).toEqual(DEFAULT_SETTINGS);
  });

  it('load a saved set that is only valid as a whole', () => {
    const storage = memory();
    saveSettings(storage, { ...DEFAULT_SETTINGS, guardS: 0.3, guardU: 0.2 });
    expect(loadSettings(storage).settings).toMatchObject({ guardS: 0.3, guardU: 0.2 });
  });

  it('round-trip through export and import', () => {
    const patch = { heightM: 1.82, camera: 'side', distanceM: 0.9, spidarUsbFilters: '2e8a' };
    const s = patchSettings(DEFAULT_SETTINGS, patch);
    const json = exportSettings(s);
    expect(JSON.parse(json)).toEqual(s);
    expect(importSettings(DEFAULT_SETTINGS, json)).toEqual(s);
  });

  it('import all or nothing: bad JSON, a non-object or one bad value change nothing', () => {
    const current = patchSettings(DEFAULT_SETTINGS, { weightKg: 80 });
    const before = structuredClone(current);
    expect(() => importSettings(current, '{"heightM": 1.8,')).toThrow(/not JSON/);
    expect(() => importSettings(current, '[1, 2]')).toThrow(/no settings object/);
    expect(() => importSettings(current, JSON.stringify({ ...current, heightM: 1.8, guardU: 0.9 }))).toThrow(/guardU/);
    expect(() => importSettings(current, '{"__proto__": {"weightKg": 1}}')).toThrow(/__proto__/);
    expect(current).toEqual(before);
  });
});
