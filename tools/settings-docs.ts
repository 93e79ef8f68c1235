// `npx tsx tools/settings-docs.ts`: prints the table of every setting, generated from SETTINGS_SCHEMA, and
// writes it to docs/settings.md (a unit test fails when the file and the schema disagree).
import { writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { constraintOf, type Label, type ParamSpec } from '../src/schema/param';
import { SETTING_GROUPS, SETTINGS_CHECKS, SETTINGS_SCHEMA } from '../src/settings/settings';

export const SETTINGS_DOC_PATH = join(dirname(fileURLToPath(import.meta.url)), '..', 'docs', 'settings.md');

const cell = (s: string): string => s.replace(/\|/g, '\\|');

function defaultText(spec: ParamSpec): string {
  if (spec.kind === 'nullable number' && spec.default === null) return `null (${spec.nullMeans.en})`;
  const v = spec.default;
  if (typeof v === 'number') return String(Number(v.toPrecision(6)));
  if (v === '') return '(empty)';
  return String(v);
}

const tied = (spec: ParamSpec): boolean =>
  SETTINGS_CHECKS.some((c) => (c.keys as readonly string[]).includes(spec.key));
const constraintText = (spec: ParamSpec): string => `${constraintOf(spec)}${tied(spec) ? ' (and below)' : ''}`;
const titleOf = (l: Label): string => (l.en === l.ja ? l.en : `${l.en} (${l.ja})`);

const row = (s: ParamSpec): string =>
  `| \`${s.key}\` | ${[s.label.en, s.label.ja, defaultText(s), s.unit || '—', constraintText(s), s.rebuilds, s.source]
    .map(cell)
    .join(' | ')} |`;

/** The whole of docs/settings.md. */
export function settingsDocs(): string {
  const sections = SETTING_GROUPS.map((g) => {
    const specs = SETTINGS_SCHEMA.filter((s) => s.group === g.id);
    return [
      `## ${titleOf(g.label)}`,
      '',
      '| key | label | ラベル | default | unit | range / constraint | rebuilds | source |',
      '|---|---|---|---|---|---|---|---|',
      ...specs.map(row),
    ].join('\n');
  });
  return [
    '# Settings',
    '',
    'Generated from `SETTINGS_SCHEMA` (`src/settings/settings.ts`, which gathers the specs of',
    '`src/mind/params.ts` and `src/control/gains.ts`) by `npx tsx tools/settings-docs.ts`; do not edit by hand.',
    'Every setting is in the *Settings* panel and in `rvh.settings.<key>`; a refused value says why and changes',
    'nothing. Ranges are inclusive. *rebuilds*: what a change rebuilds (model = the MuJoCo model, Sim α, Sim β',
    'and the mind; mind = the VH’s mind; device = the SPIDAR-H link; view = the three.js view; nothing = read',
    'when used). Sources: **paper** = Ishikawa 2005 (section given); **original** = the 2005 implementation;',
    '**ours** = a choice where both are silent, with the reason.',
    '',
    ...sections.flatMap((s) => [s, '']),
    '## Constraints between settings (設定間の制約)',
    '',
    'Checked on the whole set after every change; a change that breaks one is refused.',
    '',
    '| keys | constraint |',
    '|---|---|',
    ...SETTINGS_CHECKS.map(
      (c) =>
        `| ${c.keys.map((k) => `\`${k}\``).join(', ')} | ${cell(typeof c.message === 'string' ? c.message : c.message.en)} |`,
    ),
    '',
  ].join('\n');
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const text = settingsDocs();
  writeFileSync(SETTINGS_DOC_PATH, text);
  process.stdout.write(text);
}
