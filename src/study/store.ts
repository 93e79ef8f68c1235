// The study's persistence in the browser (IndexedDB): every answer, across reloads and participants, and the
// recorded clips of a design (so a second participant does not wait for the recording again).
import type { Answer } from './results';
import type { RecordedClip } from './record';

const DB_NAME = 'rvh-study';
const DB_VERSION = 1;
const ANSWERS = 'answers';
const CLIPS = 'clips';

const done = <T>(req: IDBRequest<T>): Promise<T> =>
  new Promise((resolve, reject) => {
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error ?? new Error('IndexedDB request failed'));
  });

export class StudyStore {
  private constructor(private readonly db: IDBDatabase) {}

  static async open(factory: IDBFactory = indexedDB): Promise<StudyStore> {
    const req = factory.open(DB_NAME, DB_VERSION);
    req.onupgradeneeded = () => {
      const db = req.result;
      if (!db.objectStoreNames.contains(ANSWERS)) db.createObjectStore(ANSWERS, { autoIncrement: true });
      if (!db.objectStoreNames.contains(CLIPS)) db.createObjectStore(CLIPS);
    };
    return new StudyStore(await done(req));
  }

  private store(name: string, mode: IDBTransactionMode): IDBObjectStore {
    return this.db.transaction(name, mode).objectStore(name);
  }

  async addAnswers(answers: readonly Answer[]): Promise<void> {
    const tx = this.db.transaction(ANSWERS, 'readwrite');
    for (const a of answers) tx.objectStore(ANSWERS).add(a);
    await new Promise<void>((resolve, reject) => {
      tx.oncomplete = () => resolve();
      tx.onerror = () => reject(tx.error ?? new Error('saving the answers failed'));
    });
  }

  async answers(): Promise<Answer[]> {
    return done(this.store(ANSWERS, 'readonly').getAll() as IDBRequest<Answer[]>);
  }

  async clearAnswers(): Promise<void> {
    await done(this.store(ANSWERS, 'readwrite').clear());
  }

  async clip(id: string): Promise<RecordedClip | undefined> {
    return done(this.store(CLIPS, 'readonly').get(id) as IDBRequest<RecordedClip | undefined>);
  }

  async putClip(id: string, clip: RecordedClip): Promise<void> {
    await done(this.store(CLIPS, 'readwrite').put(clip, id));
  }
}
