import { describe, expect, it } from 'vitest';
import { catalogProblems } from '../i18n/catalog';
import { SETTINGS_SCHEMA, patchSettings, DEFAULT_SETTINGS, SettingsError } from '../settings/settings';
import { CHOICE_TEXT, FORM_TEXT, parseTyped } from './settings-form';

const spec = (key: string) => SETTINGS_SCHEMA.find((s) => s.key === key)!;
const refusedAs = (key: string, typed: string): string => {
  try {
    patchSettings(DEFAULT_SETTINGS, { [key]: parseTyped(spec(key), typed) });
  } catch (e) {
    return (e as SettingsError).issues.map((i) => i.message.en).join('; ');
  }
  return 'accepted';
};

describe('the settings form', () => {
  it('reads numbers as typed, full-width digits and a minus sign too', () => {
    expect(parseTyped(spec('heightM'), ' 1.8 ')).toBe(1.8);
    expect(parseTyped(spec('heightM'), '１．８')).toBe(1.8);
    expect(parseTyped(spec('handKp'), '1e3')).toBe(1000);
    expect(parseTyped(spec('distanceM'), '')).toBeNull();
    expect(Number.isNaN(parseTyped(spec('heightM'), 'NaN'))).toBe(true);
    expect(parseTyped(spec('spidarUsbFilters'), ' 0483 ')).toBe(' 0483 ');
  });

  it('refuses what is not a number by quoting what was typed, with the label and the unit', () => {
    expect(refusedAs('heightM', 'tall')).toBe('Height must be 1.2–2.2 m; got "tall"');
    expect(refusedAs('heightM', '')).toBe('Height must be 1.2–2.2 m; got nothing (an empty field)');
    expect(refusedAs('heightM', '−1')).toBe('Height must be 1.2–2.2 m; got -1');
    expect(refusedAs('heightM', 'NaN')).toBe('Height must be 1.2–2.2 m; got NaN');
    expect(refusedAs('spidarBaudRate', '9600.5')).toBe(
      'SPIDAR-H baud rate must be a whole number, 1200–4000000 baud; got 9600.5',
    );
    expect(refusedAs('heightM', '1.8')).toBe('accepted');
  });

  it('names every choice of every setting in both languages', () => {
    const missing = SETTINGS_SCHEMA.flatMap((s) =>
      s.kind === 'choice' ? s.choices.filter((c) => !(c in CHOICE_TEXT)).map((c) => `${s.key}: ${c}`) : [],
    );
    expect(missing).toEqual([]);
    expect(catalogProblems('form', FORM_TEXT)).toEqual([]);
    expect(catalogProblems('choices', CHOICE_TEXT)).toEqual([]);
  });
});
