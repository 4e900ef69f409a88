import { describe, expect, it } from 'vitest';
import { createDocument } from '../../../headless/model/document';
import { downloadName, renderFileName, safeStem, sceneStem } from './fileNames';

describe('download file names', () => {
  it('uses the sample id, or the scene file name without its extension', () => {
    expect(downloadName(createDocument({ kind: 'sample', id: 'tabletop' }), 'document')).toBe('tabletop-camera.json');
    expect(downloadName(createDocument({ kind: 'file', name: 'My Rover.GLB', sha256: 'a'.repeat(64) }), 'glb')).toBe('My-Rover-camera.glb');
    expect(downloadName(createDocument(), 'csv')).toBe('untitled-camera.csv');
  });

  it('keeps the baked JSON apart from the project JSON', () => {
    const doc = createDocument({ kind: 'sample', id: 'solar' });
    expect(downloadName(doc, 'json')).toBe('solar-camera.baked.json');
    expect(downloadName(doc, 'document')).toBe('solar-camera.json');
  });

  it('reduces hostile names to a portable stem', () => {
    expect(safeStem('../../etc/passwd')).toBe('etc-passwd');
    expect(safeStem('<img src=x onerror=alert(1)>')).toBe('img-src-x-onerror-alert-1');
    expect(safeStem('...')).toBe('untitled');
    expect(safeStem('é'.repeat(200)).length).toBeLessThanOrEqual(80);
    expect(sceneStem(createDocument({ kind: 'file', name: 'scene.gltf', sha256: 'b'.repeat(64) }))).toBe('scene');
  });

  it('names renders by scene and picture size', () => {
    expect(renderFileName(createDocument({ kind: 'sample', id: 'gallery' }), { width: 1280, height: 720 }, '.mp4')).toBe('gallery-1280x720.mp4');
    expect(renderFileName(createDocument({ kind: 'file', name: 'My Rover.glb', sha256: 'a'.repeat(64) }), { width: 640, height: 360 }, '-frame0042.png')).toBe('My-Rover-640x360-frame0042.png');
  });
});
