import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { loadCoreSync } from '../../../headless/core/index';
import type { CameraDocument } from '../../../headless/model/document';
import { FILE_SAMPLE_SCENE_IDS, SAMPLE_SCENE_IDS } from './index';

const root = fileURLToPath(new URL('../../../../', import.meta.url));
const documentOf = (id: string) => (JSON.parse(readFileSync(`${root}public/scenes/${id}.json`, 'utf8')) as { document: CameraDocument }).document;

describe('default keyframes sampled by the core', () => {
  const core = loadCoreSync(readFileSync(root + 'web/headless/core/pkg/optflowcam_core_bg.wasm'));

  for (const id of [...SAMPLE_SCENE_IDS, ...FILE_SAMPLE_SCENE_IDS].filter((s) => s !== 'fig4-gap')) {
    it(`${id}: the OptFlowCam spline has no gaps and finite samples`, () => {
      const doc = documentOf(id);
      const gaps = core.findGaps(doc.keyframes, doc.settings);
      expect(gaps, `${id} gaps`).toEqual([]);
      const samples = core.sampleUniform(doc.keyframes, doc.settings, 200);
      expect(samples.every(Number.isFinite), `${id} samples finite`).toBe(true);
    });
  }
});
