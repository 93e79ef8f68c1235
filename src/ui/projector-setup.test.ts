import { describe, expect, it } from 'vitest';
import { catalogProblems, catalogs } from '../i18n/catalog';
import { PROJECTOR_SETUP_TEXT } from './projector-setup';

describe('the projector set-up text', () => {
  it('is a registered catalog, every key in both languages with the same parameters', () => {
    expect(catalogs().get('projector set-up')).toBe(PROJECTOR_SETUP_TEXT);
    expect(catalogProblems('projector set-up', PROJECTOR_SETUP_TEXT)).toEqual([]);
  });
});
