// The study's answers: confusion matrices and accuracy (paper Fig. 17, 18), CSV and JSON export and import, and the
// merge of several machines' exports.
import { CONDITIONS, type Condition, type Trial } from './design';
import { REGIONS, attackKey, isRegion, isSide, parseAttackKey, regionIndex, type Attack, type Region } from './regions';

export const CONFIDENCE_LEVELS: readonly number[] = [1, 2, 3, 4, 5];

export interface Answer {
  participant: string;
  /** The trial's index in the participant's session (design.ts's Trial.index). */
  trial: number;
  attack: Attack;
  condition: Condition;
  occlusion: number;
  answer: Region;
  /** answer === attack.region; kept so a CSV reads on its own, and checked on import. */
  correct: boolean;
  /** From the end of the clip to the answer. */
  responseMs: number;
  /** 1 (a guess) to 5 (certain), when the design asks. */
  confidence?: number;
  /** An answer of the practice block (given feedback); results leave these out with select(…, { training: false }). */
  training: boolean;
}

export function answerTo(
  trial: Trial,
  given: { participant: string; answer: Region; responseMs: number; confidence?: number },
): Answer {
  const { participant, answer, responseMs, confidence } = given;
  const a: Answer = {
    participant,
    trial: trial.index,
    attack: trial.attack,
    condition: trial.condition,
    occlusion: trial.occlusion,
    answer,
    correct: answer === trial.attack.region,
    responseMs,
    training: trial.training,
  };
  if (confidence !== undefined) a.confidence = confidence;
  return a;
}

/** Each field left out matches every answer. */
export interface Selection {
  condition?: Condition;
  occlusion?: number;
  training?: boolean;
}

export const select = (answers: readonly Answer[], s: Selection): Answer[] =>
  answers.filter(
    (a) =>
      (s.condition === undefined || a.condition === s.condition) &&
      (s.occlusion === undefined || a.occlusion === s.occlusion) &&
      (s.training === undefined || a.training === s.training),
  );

/** What scoring needs of an answer, so the automated observer's guesses are scored by the same code. */
export type Scored = Pick<Answer, 'attack' | 'answer'>;

/** Rows: the attacked region; columns: the answer; both in REGIONS' (the paper's) order. */
export interface ConfusionMatrix {
  counts: number[][];
  /** counts over the row's total; a row with no answers is all 0. */
  shares: number[][];
  answersPerRow: number[];
}

export function confusionMatrix(answers: readonly Scored[]): ConfusionMatrix {
  const counts = REGIONS.map(() => REGIONS.map(() => 0));
  for (const a of answers) counts[regionIndex(a.attack.region)][regionIndex(a.answer)]++;
  const answersPerRow = counts.map((row) => row.reduce((s, c) => s + c, 0));
  const shares = counts.map((row, i) => row.map((c) => (answersPerRow[i] ? c / answersPerRow[i] : 0)));
  return { counts, shares, answersPerRow };
}

/** The share of answers that name the attacked region (0 with none). */
export function accuracy(answers: readonly Scored[]): number {
  return answers.length ? answers.filter((a) => a.answer === a.attack.region).length / answers.length : 0;
}

/**
 * The paper's 識別正答率: the mean of the matrix's diagonal shares. The same as accuracy() when every region has
 * as many answers, as the design makes them.
 */
export const diagonalMean = (shares: readonly (readonly number[])[]): number =>
  shares.reduce((s, row, i) => s + row[i], 0) / shares.length;

// ---- import checks, shared by CSV and JSON ----

/** Names the failing field (an Answer property) and what is wrong; the caller adds where it is. */
type Fail = (field: keyof Answer, problem: string) => never;

const show = (x: unknown): string => (typeof x === 'string' ? `"${x}"` : (JSON.stringify(x) ?? String(x)));

function checkedAnswer(raw: Record<string, unknown>, fail: Fail): Answer {
  const { participant, trial, attack, condition, occlusion, answer, correct, responseMs, confidence, training } = raw;
  if (typeof participant !== 'string' || !participant)
    fail('participant', `a non-empty text, got ${show(participant)}`);
  if (!Number.isInteger(trial) || (trial as number) < 0) fail('trial', `a whole number ≥ 0, got ${show(trial)}`);
  const { region, arm } = (attack ?? {}) as Record<string, unknown>;
  if (!isRegion(region) || !isSide(arm))
    fail('attack', `a region and an arm (head-left/right-arm), got ${show(attack)}`);
  if (!CONDITIONS.includes(condition as Condition))
    fail('condition', `one of ${CONDITIONS.join(', ')}, got ${show(condition)}`);
  if (typeof occlusion !== 'number' || !(occlusion > 0 && occlusion <= 1))
    fail('occlusion', `a share above 0 and at most 1, got ${show(occlusion)}`);
  if (!isRegion(answer)) fail('answer', `one of ${REGIONS.join(', ')}, got ${show(answer)}`);
  if (typeof correct !== 'boolean') fail('correct', `true or false, got ${show(correct)}`);
  if (correct !== (answer === region))
    fail('correct', `says ${correct} but the answer ${answer} ${correct ? 'is not' : 'is'} the attacked region`);
  if (typeof responseMs !== 'number' || !(responseMs >= 0) || !Number.isFinite(responseMs))
    fail('responseMs', `a time ≥ 0 ms, got ${show(responseMs)}`);
  if (confidence !== undefined && !CONFIDENCE_LEVELS.includes(confidence as number))
    fail('confidence', `one of ${CONFIDENCE_LEVELS.join(', ')} or none, got ${show(confidence)}`);
  if (typeof training !== 'boolean') fail('training', `true or false, got ${show(training)}`);
  const a: Answer = {
    participant,
    trial: trial as number,
    attack: { region, arm },
    condition: condition as Condition,
    occlusion,
    answer,
    correct,
    responseMs,
    training,
  };
  if (confidence !== undefined) a.confidence = confidence as number;
  return a;
}

// ---- CSV ----

/**
 * The columns, in order. `attack` is written as attackKey() does: the VH's region, a slash, the avatar's arm
 * (`head-left/right-arm`). `confidence` is there only when some answer has one (empty in rows without), and
 * `training` only when some answer is a practice one, so the paper's design gives exactly the base columns.
 */
const CSV_BASE = ['participant', 'trial', 'attack', 'condition', 'occlusion', 'answer', 'correct', 'response_time_ms'];
const CSV_FIELD: Record<string, keyof Answer> = { response_time_ms: 'responseMs' };

function csvField(text: string): string {
  return /[",\r\n]|^\s|\s$/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

function csvColumns(answers: readonly Answer[]): string[] {
  return [
    ...CSV_BASE,
    ...(answers.some((a) => a.confidence !== undefined) ? ['confidence'] : []),
    ...(answers.some((a) => a.training) ? ['training'] : []),
  ];
}

function csvValues(a: Answer): Record<string, string> {
  return {
    participant: a.participant,
    trial: String(a.trial),
    attack: attackKey(a.attack),
    condition: a.condition,
    occlusion: String(a.occlusion),
    answer: a.answer,
    correct: String(a.correct),
    response_time_ms: String(a.responseMs),
    confidence: a.confidence === undefined ? '' : String(a.confidence),
    training: String(a.training),
  };
}

/** One line per answer and a header, RFC 4180 (CRLF, quotes doubled in quoted fields). */
export function toCsv(answers: readonly Answer[]): string {
  const columns = csvColumns(answers);
  const rows = answers.map((a) => {
    const v = csvValues(a);
    return columns.map((c) => csvField(v[c])).join(',');
  });
  return [columns.join(','), ...rows].map((l) => `${l}\r\n`).join('');
}

/** The records of a CSV text, each with the line it starts on (a quoted field may span lines). */
function csvRecords(text: string): { line: number; fields: string[] }[] {
  const records: { line: number; fields: string[] }[] = [];
  let fields: string[] = [];
  let field = '';
  let inQuotes = false;
  let closed = false;
  let line = 1;
  let start = 1;
  const endRecord = () => {
    fields.push(field);
    if (fields.length > 1 || fields[0] !== '' || closed) records.push({ line: start, fields });
    fields = [];
    field = '';
    closed = false;
  };
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (inQuotes) {
      if (c === '"' && text[i + 1] === '"') {
        field += '"';
        i++;
      } else if (c === '"') {
        inQuotes = false;
        closed = true;
      } else {
        if (c === '\n') line++;
        field += c;
      }
    } else if (c === ',') {
      fields.push(field);
      field = '';
      closed = false;
    } else if (c === '\r' || c === '\n') {
      if (c === '\r' && text[i + 1] === '\n') i++;
      endRecord();
      start = ++line;
    } else if (closed) {
      throw new Error(`line ${line}: text after a closing quote`);
    } else if (c === '"') {
      if (field) throw new Error(`line ${line}: a quote inside an unquoted field`);
      inQuotes = true;
    } else field += c;
  }
  if (inQuotes) throw new Error(`line ${start}: a quoted field is not closed`);
  if (field || fields.length || closed) endRecord();
  return records;
}

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
const CSV_HEADERS = [[], ['confidence'], ['training'], ['confidence', 'training']].map((o) =>
  [...CSV_BASE, ...o].join(','),
);
const BOOLEAN: Record<string, boolean> = { true: true, false: false };

/** Reads toCsv's output back; throws on the first problem, naming its line and column. */
export function fromCsv(text: string): Answer[] {
  const [header, ...rows] = csvRecords(text.replace(/^\uFEFF/, ''));
  if (!header) throw new Error('line 1: no header');
  if (!CSV_HEADERS.includes(header.fields.join(',')))
    throw new Error(`line ${header.line}: the header must be ${CSV_BASE.join(',')}[,confidence][,training]`);
  const columns = header.fields;
  return rows.map(({ line, fields }) => {
    if (fields.length !== columns.length)
      throw new Error(`line ${line}: ${fields.length} fields, but the header has ${columns.length}`);
    const text = Object.fromEntries(columns.map((c, i) => [c, fields[i]]));
    const column = (field: keyof Answer) => columns.find((c) => (CSV_FIELD[c] ?? c) === field) ?? field;
    const fail: Fail = (field, problem) => {
      throw new Error(`line ${line}, ${column(field)}: ${problem}`);
    };
    const number = (c: string): unknown => (NUMBER.test(text[c]) ? Number(text[c]) : text[c]);
    const boolean = (c: string): unknown => BOOLEAN[text[c]] ?? text[c];
    return checkedAnswer(
      {
        participant: text.participant,
        trial: number('trial'),
        attack: parseAttackKey(text.attack) ?? text.attack,
        condition: text.condition,
        occlusion: number('occlusion'),
        answer: text.answer,
        correct: boolean('correct'),
        responseMs: number('response_time_ms'),
        confidence: text.confidence ? number('confidence') : undefined,
        training: 'training' in text ? boolean('training') : false,
      },
      fail,
    );
  });
}

// ---- JSON ----

export const EXPORT_FORMAT = 'rvh-study';
export const EXPORT_VERSION = 1;

export interface StudyExport {
  format: typeof EXPORT_FORMAT;
  version: typeof EXPORT_VERSION;
  /** ISO 8601. */
  exportedAt: string;
  answers: Answer[];
}

export const studyExport = (answers: readonly Answer[], now: Date = new Date()): StudyExport => ({
  format: EXPORT_FORMAT,
  version: EXPORT_VERSION,
  exportedAt: now.toISOString(),
  answers: [...answers],
});

export const toJson = (e: StudyExport): string => `${JSON.stringify(e, null, 2)}\n`;

/** Reads toJson's output back; throws on the first problem, naming where it is (`answers[3].attack`). */
export function fromJson(text: string): StudyExport {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    throw new Error(`not JSON (${(e as Error).message})`);
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data)) throw new Error('not a study export object');
  const { format, version, exportedAt, answers } = data as Record<string, unknown>;
  if (format !== EXPORT_FORMAT) throw new Error(`format: "${EXPORT_FORMAT}" expected, got ${show(format)}`);
  if (version !== EXPORT_VERSION) throw new Error(`version: ${EXPORT_VERSION} expected, got ${show(version)}`);
  if (typeof exportedAt !== 'string' || Number.isNaN(Date.parse(exportedAt)))
    throw new Error(`exportedAt: a date expected, got ${show(exportedAt)}`);
  if (!Array.isArray(answers)) throw new Error(`answers: a list expected, got ${show(answers)}`);
  return {
    format,
    version,
    exportedAt,
    answers: answers.map((raw: unknown, i) => {
      const fail: Fail = (field, problem) => {
        throw new Error(`answers[${i}].${field}: ${problem}`);
      };
      if (typeof raw !== 'object' || raw === null) throw new Error(`answers[${i}]: an object expected`);
      return checkedAnswer(raw as Record<string, unknown>, fail);
    }),
  };
}

// ---- merging ----

export interface Aggregate {
  /** Every distinct answer, in the order first seen. */
  answers: Answer[];
  /** Answers dropped as copies of one already there (the same file imported twice, say). */
  duplicates: number;
  /** Answers dropped because one with the same participant, trial, condition and occlusion differs: a reused id. */
  conflicts: Answer[];
}

/** Merges exports; an answer is identified by participant + trial + condition + occlusion, and kept once. */
export function aggregate(exports: readonly StudyExport[]): Aggregate {
  const seen = new Map<string, string>();
  const out: Aggregate = { answers: [], duplicates: 0, conflicts: [] };
  for (const a of exports.flatMap((e) => e.answers)) {
    const id = JSON.stringify([a.participant, a.trial, a.condition, a.occlusion]);
    const v = csvValues(a);
    const content = JSON.stringify(Object.keys(v).map((k) => v[k]));
    const first = seen.get(id);
    if (first === undefined) {
      seen.set(id, content);
      out.answers.push(a);
    } else if (first === content) out.duplicates++;
    else out.conflicts.push(a);
  }
  return out;
}
