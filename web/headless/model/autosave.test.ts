import { describe, it, expect } from 'vitest';
import { AUTOSAVE_BACKUP_PREFIX, AUTOSAVE_KEY, Autosave, backupKeys, loadAutosave, MAX_AUTOSAVE_BACKUPS, saveAutosave } from './autosave';
import { FakeStorage } from './storage.testing';
import { testDocument } from './testing';

const NOW = new Date('2025-03-04T05:06:07.089Z');
const BACKUP = 'optflowcam.autosave.backup.2025-03-04T05:06:07.089Z';

describe('saveAutosave', () => {
  it('writes { savedAt, document } JSON under the autosave key', () => {
    const storage = new FakeStorage();
    expect(saveAutosave(storage, testDocument(), NOW)).toEqual({ ok: true });
    expect(JSON.parse(storage.items.get(AUTOSAVE_KEY)!)).toEqual({ savedAt: NOW.toISOString(), document: testDocument() });
  });

  it('returns a message instead of throwing when storage is full', () => {
    const storage = new FakeStorage();
    storage.fullFor.add('*');
    const result = saveAutosave(storage, testDocument(), NOW);
    expect(result).toEqual({ ok: false, cause: 'full', message: expect.stringMatching(/storage for this page is full.*not saved.*Export JSON/) });
    // Said once (the editor used to print "Autosave failed: Autosave failed: …").
    expect(!result.ok && result.message.match(/Autosave failed/g)).toHaveLength(1);
  });

  it('reports other storage errors too', () => {
    const storage = new FakeStorage();
    storage.brokenWith = new Error('SecurityError: access denied');
    expect(saveAutosave(storage, testDocument(), NOW)).toEqual({ ok: false, cause: 'unavailable', message: expect.stringContaining('access denied') });
  });
});

describe('loadAutosave', () => {
  it('is empty when nothing is saved or storage is unavailable', () => {
    expect(loadAutosave(new FakeStorage(), NOW)).toEqual({ kind: 'empty' });
    const broken = new FakeStorage();
    broken.brokenWith = new Error('disabled');
    expect(loadAutosave(broken, NOW)).toEqual({ kind: 'empty' });
  });

  it('restores what saveAutosave wrote, deep-equal', () => {
    const storage = new FakeStorage();
    saveAutosave(storage, testDocument(), NOW);
    expect(loadAutosave(storage, NOW)).toEqual({ kind: 'restored', document: testDocument() });
    expect(storage.items.has(AUTOSAVE_KEY)).toBe(true);
  });

  it('restores an older (version-0) document migrated', () => {
    const storage = new FakeStorage();
    storage.items.set(AUTOSAVE_KEY, JSON.stringify({ savedAt: 'x', document: [{ eye: [0, 1, 5], poi: [0, 0, 0] }] }));
    const outcome = loadAutosave(storage, NOW);
    expect(outcome.kind === 'restored' && outcome.document.keyframes.map((k) => k.id)).toEqual(['k1']);
  });

  const badData: [string, string, RegExp][] = [
    ['corrupt JSON', '{"savedAt": "2025", "document": {"format": "optfl', /not valid JSON/],
    ['no document', '{"savedAt": "2025"}', /does not contain a document/],
    ['an invalid document', JSON.stringify({ savedAt: 'x', document: { ...testDocument(), settings: { ...testDocument().settings, fps: 0 } } }), /settings\.fps/],
    ['a future version', JSON.stringify({ savedAt: 'x', document: { ...testDocument(), version: 4 } }), /newer version 4/],
  ];
  it.each(badData)('sets aside %s, keeping the exact text in a backup', (_name, raw, reason) => {
    const storage = new FakeStorage();
    storage.items.set(AUTOSAVE_KEY, raw);
    const outcome = loadAutosave(storage, NOW);
    expect(outcome).toEqual({ kind: 'set-aside', backupKey: BACKUP, reason: expect.stringMatching(reason) });
    expect(outcome.kind === 'set-aside' && outcome.reason).toContain(BACKUP);
    expect(storage.items.get(BACKUP)).toBe(raw);
    expect(storage.items.has(AUTOSAVE_KEY)).toBe(false);
  });

  it('never overwrites an existing backup', () => {
    const storage = new FakeStorage();
    storage.items.set(BACKUP, 'older backup');
    storage.items.set(`${BACKUP}-2`, 'another');
    storage.items.set(AUTOSAVE_KEY, 'garbage');
    const outcome = loadAutosave(storage, NOW);
    expect(outcome.kind === 'set-aside' && outcome.backupKey).toBe(`${BACKUP}-3`);
    expect(storage.items.get(BACKUP)).toBe('older backup');
    expect(storage.items.get(`${BACKUP}-2`)).toBe('another');
    expect(storage.items.get(`${BACKUP}-3`)).toBe('garbage');
  });

  it('keeps the original in place when the backup cannot be written, and says autosave is paused', () => {
    const storage = new FakeStorage();
    storage.items.set(AUTOSAVE_KEY, 'garbage');
    storage.fullFor.add(BACKUP);
    const outcome = loadAutosave(storage, NOW);
    expect(outcome).toEqual({ kind: 'held', reason: expect.stringMatching(/full.*left in place.*paused/) });
    expect(storage.items.get(AUTOSAVE_KEY)).toBe('garbage');
    expect(storage.items.has(BACKUP)).toBe(false);
  });
});

describe('Autosave: nothing is overwritten before it is safe', () => {
  const later = (ms: number) => () => new Date(NOW.getTime() + ms);

  it('never overwrites an unreadable autosave it could not back up, and backs it up once there is room', () => {
    const storage = new FakeStorage();
    storage.items.set(AUTOSAVE_KEY, 'precious but unreadable');
    storage.capacity = storage.used + 10; // no room for a copy
    const autosave = new Autosave(storage, later(0));
    expect(autosave.load().kind).toBe('held');
    expect(autosave.heldText()).toBe('precious but unreadable');
    for (let i = 0; i < 3; i++) {
      expect(autosave.save(testDocument())).toEqual({ ok: false, cause: 'held', message: expect.stringMatching(/paused.*not saved.*Export JSON/) });
      expect(storage.items.get(AUTOSAVE_KEY)).toBe('precious but unreadable');
    }
    storage.capacity = Infinity; // the user freed some space
    expect(autosave.save(testDocument())).toEqual({ ok: true });
    expect(storage.items.get(backupKeys(storage)[0]!)).toBe('precious but unreadable');
    expect(loadAutosave(storage, NOW)).toEqual({ kind: 'restored', document: testDocument() });
    expect(autosave.heldText()).toBeNull();
  });

  it('resumes when the user discards the unreadable autosave', () => {
    const storage = new FakeStorage();
    storage.items.set(AUTOSAVE_KEY, 'garbage');
    storage.fullFor.add(BACKUP);
    const autosave = new Autosave(storage, later(0));
    autosave.load();
    autosave.discardHeld();
    expect(autosave.save(testDocument())).toEqual({ ok: true });
  });

  it('backs up unreadable data that appears under the key while the editor runs (another tab) before writing', () => {
    const storage = new FakeStorage();
    const autosave = new Autosave(storage, later(5));
    autosave.load();
    expect(autosave.save(testDocument())).toEqual({ ok: true });
    storage.items.set(AUTOSAVE_KEY, '{"savedAt": "x", "document": {"version": 99');
    expect(autosave.save(testDocument())).toEqual({ ok: true });
    expect(backupKeys(storage).map((k) => storage.items.get(k))).toEqual(['{"savedAt": "x", "document": {"version": 99']);
  });

  it('overwrites its own saves and readable autosaves without making backups', () => {
    const storage = new FakeStorage();
    saveAutosave(storage, testDocument([]), NOW);
    const autosave = new Autosave(storage, later(0));
    expect(autosave.load().kind).toBe('restored');
    for (let i = 0; i < 5; i++) expect(autosave.save(testDocument())).toEqual({ ok: true });
    expect(backupKeys(storage)).toEqual([]);
  });
});

describe('backups are pruned', () => {
  const backup = (ms: number) => `${AUTOSAVE_BACKUP_PREFIX}${new Date(NOW.getTime() + ms).toISOString()}`;

  it(`keeps at most ${MAX_AUTOSAVE_BACKUPS}, removing the oldest, at load and for each new backup`, () => {
    const storage = new FakeStorage();
    for (let i = 0; i < 6; i++) storage.items.set(backup(-1000 * (i + 1)), `old ${i}`);
    storage.items.set(AUTOSAVE_KEY, 'garbage');
    const outcome = loadAutosave(storage, NOW);
    expect(outcome.kind).toBe('set-aside');
    expect(backupKeys(storage)).toEqual([backup(-2000), backup(-1000), BACKUP]);
    expect(storage.items.get(BACKUP)).toBe('garbage');
  });

  it('orders keys made in the same millisecond by their counter', () => {
    const storage = new FakeStorage();
    for (const suffix of ['-10', '', '-2', '-3']) storage.items.set(`${BACKUP}${suffix}`, suffix);
    expect(backupKeys(storage)).toEqual([BACKUP, `${BACKUP}-2`, `${BACKUP}-3`, `${BACKUP}-10`]);
  });

  it('makes room for a new backup by pruning the oldest first when the quota is reached', () => {
    const storage = new FakeStorage();
    for (let i = 0; i < MAX_AUTOSAVE_BACKUPS; i++) storage.items.set(backup(-1000 * (i + 1)), 'x'.repeat(100));
    storage.items.set(AUTOSAVE_KEY, 'y'.repeat(100));
    storage.capacity = storage.used + 20; // room for a key, not for another copy
    const outcome = loadAutosave(storage, NOW);
    expect(outcome).toMatchObject({ kind: 'set-aside', backupKey: BACKUP });
    expect(storage.items.get(BACKUP)).toBe('y'.repeat(100));
    expect(backupKeys(storage)).toHaveLength(MAX_AUTOSAVE_BACKUPS);
    expect(storage.items.has(backup(-3000))).toBe(false);
  });
});

describe('autosaves of older versions', () => {
  it('restores a version-1 autosave migrated to eye offsets, and the next save writes version 2', () => {
    const storage = new FakeStorage();
    const v1 = { ...testDocument(), version: 1, keyframes: testDocument().keyframes.map(({ eyeOffset, ...k }) => ({ ...k, eye: eyeOffset.map((c, i) => c + k.poi[i]!) })) };
    storage.items.set(AUTOSAVE_KEY, JSON.stringify({ savedAt: 'x', document: v1 }));
    const autosave = new Autosave(storage, () => NOW);
    expect(autosave.load()).toEqual({ kind: 'restored', document: testDocument() });
    expect(autosave.save(testDocument())).toEqual({ ok: true });
    expect(JSON.parse(storage.items.get(AUTOSAVE_KEY)!).document.version).toBe(2);
    expect(backupKeys(storage)).toEqual([]);
  });
});
