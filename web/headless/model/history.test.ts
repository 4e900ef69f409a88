import { describe, it, expect } from 'vitest';
import { updateKeyframe, updateSettings } from './edit';
import { History, type HistoryReason } from './history';
import type { CameraDocument } from './schema';
import { testDocument } from './testing';

const fps = (n: number) => (d: CameraDocument) => updateSettings(d, { fps: n });

function recorded(history: History): HistoryReason[] {
  const reasons: HistoryReason[] = [];
  history.subscribe((_doc, reason) => reasons.push(reason));
  return reasons;
}

describe('History: apply, undo, redo', () => {
  it('makes one entry per apply and walks back and forth', () => {
    const start = testDocument();
    const h = new History(start);
    expect(h.canUndo).toBe(false);
    h.apply('Set 24 fps', fps(24));
    h.apply('Set 60 fps', fps(60));
    expect(h.document.settings.fps).toBe(60);
    expect(h.undoLabel()).toBe('Set 60 fps');
    expect(h.undo()).toBe(true);
    expect(h.document.settings.fps).toBe(24);
    expect(h.redoLabel()).toBe('Set 60 fps');
    expect(h.undo()).toBe(true);
    expect(h.document).toBe(start);
    expect(h.undo()).toBe(false);
    expect(h.redo()).toBe(true);
    expect(h.redo()).toBe(true);
    expect(h.document.settings.fps).toBe(60);
    expect(h.redo()).toBe(false);
  });

  it('clears redo after a new apply', () => {
    const h = new History(testDocument());
    h.apply('a', fps(24));
    h.undo();
    expect(h.canRedo).toBe(true);
    h.apply('b', fps(50));
    expect(h.canRedo).toBe(false);
    expect(h.redoLabel()).toBeUndefined();
    expect(h.undoLabel()).toBe('b');
  });

  it('makes no entry and no notification when nothing changes', () => {
    const h = new History(testDocument());
    const reasons = recorded(h);
    h.apply('nothing', (d) => d);
    h.apply('refused edit', (d) => updateSettings(d, { rho: -1 }));
    expect(h.canUndo).toBe(false);
    expect(reasons).toEqual([]);
  });

  it('drops the oldest entry beyond the limit', () => {
    const start = testDocument();
    const h = new History(start, { limit: 3 });
    for (const n of [10, 20, 30, 40, 50]) h.apply(`fps ${n}`, fps(n));
    let undone = 0;
    while (h.undo()) undone++;
    expect(undone).toBe(3);
    expect(h.document.settings.fps).toBe(20);
    expect(() => new History(start, { limit: 0 })).toThrow(RangeError);
  });

  it('keeps 200 entries by default', () => {
    const h = new History(testDocument());
    for (let i = 0; i < 205; i++) h.apply(`fps ${i}`, fps(1 + (i % 200)));
    let undone = 0;
    while (h.undo()) undone++;
    expect(undone).toBe(200);
  });
});

describe('History: transactions (drags)', () => {
  const drag = (to: number) => (d: CameraDocument) => updateKeyframe(d, 'k2', { eyeOffset: [to, 1, 7] });

  it('gives one entry per drag, with live updates in between', () => {
    const start = testDocument();
    const h = new History(start);
    const reasons = recorded(h);
    h.begin('Move B');
    expect(h.inTransaction).toBe(true);
    h.update(drag(1));
    h.update(drag(2));
    h.update(drag(3));
    expect(h.canUndo).toBe(false);
    h.commit();
    expect(h.inTransaction).toBe(false);
    expect(reasons).toEqual(['update', 'update', 'update', 'commit']);
    expect(h.document.keyframes[1]!.eyeOffset[0]).toBe(3);
    expect(h.undoLabel()).toBe('Move B');
    h.undo();
    expect(h.document).toBe(start);
    expect(h.canUndo).toBe(false);
  });

  it('cancel restores the document from before begin and notifies', () => {
    const start = testDocument();
    const h = new History(start);
    h.apply('fps', fps(24));
    const before = h.document;
    const reasons = recorded(h);
    h.begin('Move B');
    h.update(drag(5));
    h.cancel();
    expect(h.document).toBe(before);
    expect(reasons).toEqual(['update', 'cancel']);
    expect(h.undoLabel()).toBe('fps');
  });

  it('a commit without change makes no entry', () => {
    const h = new History(testDocument());
    h.begin('Click');
    h.commit();
    expect(h.canUndo).toBe(false);
  });

  it('undo during a transaction cancels it first, then undoes', () => {
    const start = testDocument();
    const h = new History(start);
    h.apply('fps', fps(24));
    const reasons = recorded(h);
    h.begin('Move B');
    h.update(drag(5));
    expect(h.undo()).toBe(true);
    expect(reasons).toEqual(['update', 'cancel', 'undo']);
    expect(h.document).toBe(start);
    expect(h.inTransaction).toBe(false);
  });

  it('apply during a transaction cancels the drag', () => {
    const h = new History(testDocument());
    h.begin('Move B');
    h.update(drag(5));
    h.apply('fps', fps(24));
    expect(h.document.keyframes[1]!.eyeOffset[0]).toBe(0);
    expect(h.document.settings.fps).toBe(24);
    h.undo();
    expect(h.canUndo).toBe(false);
  });

  it('update outside a transaction is a programming error', () => {
    expect(() => new History(testDocument()).update(fps(24))).toThrow(/begin/);
  });
});

describe('History: replace and subscribe', () => {
  it('replace is one undoable entry', () => {
    const start = testDocument();
    const imported = testDocument([]);
    const h = new History(start);
    const reasons = recorded(h);
    h.replace('Open file', imported);
    expect(h.document).toBe(imported);
    expect(h.undoLabel()).toBe('Open file');
    h.undo();
    expect(h.document).toBe(start);
    expect(reasons).toEqual(['replace', 'undo']);
  });

  it('replace with resetHistory clears both stacks', () => {
    const h = new History(testDocument());
    h.apply('a', fps(24));
    h.apply('b', fps(25));
    h.undo();
    h.replace('Open', testDocument([]), true);
    expect(h.canUndo).toBe(false);
    expect(h.canRedo).toBe(false);
  });

  it('passes the new document and stops after unsubscribe', () => {
    const h = new History(testDocument());
    const seen: number[] = [];
    const stop = h.subscribe((doc) => seen.push(doc.settings.fps));
    h.apply('a', fps(24));
    stop();
    h.apply('b', fps(25));
    expect(seen).toEqual([24]);
  });
});
