import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { loadCoreSync } from '../../../headless/core/index';
import type { CameraDocument } from '../../../headless/model/document';

const root = fileURLToPath(new URL('../../../../', import.meta.url));
const doc = (JSON.parse(readFileSync(root + 'public/scenes/fig4-gap.json', 'utf8')) as { document: CameraDocument }).document;

describe('fig4-gap default keyframes (paper Fig. 4)', () => {
  const core = loadCoreSync(readFileSync(root + 'web/headless/core/pkg/optflowcam_core_bg.wasm'));

  it('give the OptFlowCam Catmull-Rom spline at least one gap', () => {
    const gaps = core.findGaps(doc.keyframes, doc.settings);
    expect(gaps.length, `gaps: ${JSON.stringify(gaps)}`).toBeGreaterThanOrEqual(1);
  });

  it('are repaired by Fix gaps', () => {
    const fix = core.fixGaps(doc.keyframes, doc.settings);
    expect(fix.inserted.length).toBeGreaterThanOrEqual(1);
    expect(fix.remaining, `remaining: ${JSON.stringify(fix.remaining)}`).toEqual([]);
  });
});
