import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { eyeOf, parseDocument, type CameraDocument, type Keyframe } from '../../../headless/model/document';
import { deepZoomLevelFrame, deepZoomDirection } from './deepZoom';
import { FILE_SAMPLE_SCENE_IDS, SAMPLE_SCENE_IDS } from './index';
import { SOLAR_BODIES } from './solar';
import { GALACTIC_CENTRE, HOME_STARS } from './starField';

const dir = fileURLToPath(new URL('../../../../public/scenes/', import.meta.url));
const readJson = (name: string): unknown => JSON.parse(readFileSync(dir + name, 'utf8'));

interface Manifest {
  id: string; name: string; description: string; units: string; content: string[];
  initialView: { eye: number[]; poi: number[]; up: number[]; fov: number };
  document: CameraDocument;
}

const manifest = (id: string) => readJson(`${id}.json`) as Manifest;
const v = (a: readonly number[]) => new THREE.Vector3(a[0], a[1], a[2]);

describe('scene manifests', () => {
  it('index.json lists exactly the builders, in order, with names and descriptions', () => {
    const index = readJson('index.json') as { id: string; name: string; description: string }[];
    expect(index.map((e) => e.id)).toEqual([...SAMPLE_SCENE_IDS, ...FILE_SAMPLE_SCENE_IDS]);
    for (const entry of index) {
      expect(entry.name.length, entry.id).toBeGreaterThan(0);
      expect(entry.description.length, entry.id).toBeGreaterThan(10);
      expect(manifest(entry.id).name).toBe(entry.name);
    }
  });

  for (const id of [...SAMPLE_SCENE_IDS, ...FILE_SAMPLE_SCENE_IDS]) {
    it(`${id}.json: valid version-1 document for sample "${id}", ≥ 2 user keyframes, a sane initial view`, () => {
      const m = manifest(id);
      expect(m.id).toBe(id);
      expect(m.units.length).toBeGreaterThan(0);
      expect(m.content.length).toBeGreaterThan(0);
      const parsed = parseDocument(m.document);
      if (!parsed.ok) throw new Error(`${id}: ${JSON.stringify(parsed.issues)}`);
      expect(parsed.migratedFrom).toBeUndefined();
      expect(parsed.document.scene).toEqual({ kind: 'sample', id });
      expect(parsed.document.keyframes.length).toBeGreaterThanOrEqual(2);
      expect(parsed.document.keyframes.every((k) => k.origin === 'user')).toBe(true);
      const view = m.initialView;
      expect(v(view.eye).distanceTo(v(view.poi))).toBeGreaterThan(0);
      expect(view.fov).toBeGreaterThan(1);
      expect(view.fov).toBeLessThan(120);
    });
  }

  it('fig4-gap: keyframes at frames 0, 80 and 100 at 30 fps', () => {
    const doc = manifest('fig4-gap').document;
    expect(doc.settings.fps).toBe(30);
    expect(doc.keyframes.map((k) => Math.round(k.time * doc.settings.fps))).toEqual([0, 80, 100]);
  });

  it('deep-zoom: from 2 units to about 1.4e-12 units from the surface', () => {
    const keys = manifest('deep-zoom').document.keyframes;
    const first = keys[0]!;
    const last = keys[keys.length - 1]!;
    expect(v(eyeOf(first)).length() - 1).toBeCloseTo(2, 6);
    const deepest = deepZoomLevelFrame(4);
    const surfaceDistance = v(eyeOf(last)).distanceTo(deepest.center) - deepest.radius;
    expect(surfaceDistance).toBeGreaterThan(1e-12);
    expect(surfaceDistance).toBeLessThan(1.5e-12);
    const focus = deepest.center.clone().addScaledVector(deepZoomDirection(4), deepest.radius);
    expect(v(last.poi).distanceTo(focus)).toBeLessThan(1e-15);
  });

  it('solar: from 3.9 pc to 3.2e9 m from the star, then to the planet', () => {
    const [a, b, c] = manifest('solar').document.keyframes as [Keyframe, Keyframe, Keyframe];
    const parsec = 3.0857e16;
    expect(v(a.eyeOffset).length() / parsec).toBeCloseTo(3.9, 1);
    expect(v(eyeOf(b)).distanceTo(SOLAR_BODIES.sun.position) / 3.22e9).toBeCloseTo(1, 3);
    expect(v(c.poi).distanceTo(SOLAR_BODIES.planet.position) / SOLAR_BODIES.planet.radius).toBeLessThan(1e-3);
  });

  it('star-field: from 1e-4 ly (6 AU) beside the home star to the whole galaxy, a zoom of more than 1e9', () => {
    const keys = manifest('star-field').document.keyframes;
    const first = keys[0]!;
    const last = keys[keys.length - 1]!;
    expect(v(first.poi).toArray()).toEqual([...HOME_STARS[0].position]);
    expect(v(last.poi).toArray()).toEqual([...GALACTIC_CENTRE]);
    expect(v(last.eyeOffset).length() / v(first.eyeOffset).length()).toBeGreaterThan(1e9);
  });
});
