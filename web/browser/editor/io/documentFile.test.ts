import { describe, expect, it } from 'vitest';
import { createDocument } from '../../../headless/model/document';
import { documentFileText, isDocumentFileName, readDocumentText } from './documentFile';
import { writeBakedJson } from '../../../headless/export/baked';
import { lookAtSamples } from '../../../headless/export/testing/samples';

const doc = {
  ...createDocument({ kind: 'sample', id: 'tabletop' }),
  keyframes: [
    { id: 'k1', time: 0, poi: [0, 0, 0], eyeOffset: [0, 1, 5], up: [0, 1, 0], fov: 50, origin: 'user' },
    { id: 'k2', time: 2, poi: [0, 0, 0], eyeOffset: [5, 1, 0], up: [0, 1, 0], fov: 40, origin: 'user' },
  ],
} as ReturnType<typeof createDocument>;

describe('project JSON files', () => {
  it('round-trips the document exactly through its pretty-printed text', () => {
    const text = documentFileText(doc);
    expect(text).toContain('\n  "format": "optflowcam-document"');
    const read = readDocumentText(text, 'a.json');
    expect(read).toEqual({ ok: true, document: doc });
  });

  it('names the JSON syntax problem and the file', () => {
    const read = readDocumentText('{"format": ', 'broken.json');
    expect(read.ok).toBe(false);
    if (!read.ok) expect(read.message).toMatch(/^"broken\.json" is not valid JSON \(.+\)\. The current document is unchanged\.$/);
  });

  it('names the invalid fields', () => {
    const bad = JSON.parse(documentFileText(doc));
    bad.keyframes[1].fov = 500;
    bad.settings.fps = 0;
    const read = readDocumentText(JSON.stringify(bad), 'bad.json');
    expect(read.ok).toBe(false);
    if (!read.ok) {
      expect(read.message).toContain('keyframes[1].fov');
      expect(read.message).toContain('settings.fps');
      expect(read.message).not.toContain('.;');
      expect(read.message).not.toContain('..');
    }
  });

  it('routes .json files (any case) as documents', () => {
    expect(isDocumentFileName('path.JSON')).toBe(true);
    expect(isDocumentFileName('scene.glb')).toBe(false);
  });
});

describe('a baked camera recording given as a project', () => {
  it('says it is a recording and names Import camera path…, the way to open it', () => {
    const read = readDocumentText(writeBakedJson(lookAtSamples({ offset: [0, 0, 0], fps: 30 }), 30), 'shot.baked.json');
    expect(read.ok).toBe(false);
    if (!read.ok) {
      expect(read.message).toBe('"shot.baked.json" is a baked camera recording (Export… → Baked cameras, JSON), not a project: open it with Import camera path… to turn it into keyframes. The current document is unchanged.');
      expect(read.details).toEqual(['This is a baked camera recording (Export… → Baked cameras, JSON), not a project: open it with Import camera path… to turn it into keyframes.']);
    }
  });
});
