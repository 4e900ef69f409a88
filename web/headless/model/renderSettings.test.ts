import { describe, expect, it } from 'vitest';
import { parseDocument } from './document';
import { DEFAULT_RENDER_SETTINGS, renderSettingsOf, type RenderSettings } from './renderSettings';
import { asJson, testDocument, versionOneDocument } from './testing';

const portrait: RenderSettings = {
  size: { width: 1080, height: 1920 }, aspectKeep: 'horizontal', background: 'transparent', supersample: 2, shutterAngle: 180, subframes: 16, projection: 'perspective',
};

function parseWithRender(render: unknown) {
  return parseDocument({ ...(asJson(testDocument()) as object), render });
}

describe('the optional render block', () => {
  it('is absent from a version-2 document without it, which renders with the defaults (off)', () => {
    const result = parseDocument(asJson(testDocument()));
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect('render' in result.document).toBe(false);
    expect(renderSettingsOf(result.document)).toEqual(DEFAULT_RENDER_SETTINGS);
    expect(DEFAULT_RENDER_SETTINGS).toMatchObject({ size: null, background: 'scene', supersample: 1, shutterAngle: 0, projection: 'perspective' });
  });

  it('round-trips through JSON unchanged', () => {
    const result = parseWithRender(portrait);
    expect(result.ok && result.document.render).toEqual(portrait);
    if (!result.ok) return;
    const again = parseDocument(JSON.parse(JSON.stringify(result.document)));
    expect(again.ok && again.document.render).toEqual(portrait);
  });

  it('fills fields left out of the block with their defaults', () => {
    const result = parseWithRender({ shutterAngle: 90 });
    expect(result.ok && result.document.render).toEqual({ ...DEFAULT_RENDER_SETTINGS, shutterAngle: 90 });
  });

  it('names the path of every bad field', () => {
    const result = parseWithRender({ size: { width: 0, height: 1.5 }, aspectKeep: 'diagonal', background: 'glass', supersample: 3, shutterAngle: 400, subframes: 2, projection: 'fisheye' });
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.issues.map((i) => i.path)).toEqual([
      'render.size.width', 'render.size.height', 'render.aspectKeep', 'render.background', 'render.supersample', 'render.shutterAngle', 'render.subframes', 'render.projection',
    ]);
    expect(result.issues[4]!.message).toBe('Must be 1, 2 or 4; got 3.');
    expect(parseWithRender('big').ok).toBe(false);
    expect(parseWithRender({ size: [1, 2] }).ok).toBe(false);
  });

  it('survives the migration from version 1', () => {
    const v1 = { ...versionOneDocument([{ time: 0, eye: [0, 1, 5], poi: [0, 0, 0] }, { time: 2, eye: [1, 1, 5], poi: [0, 0, 0] }]), render: portrait };
    const result = parseDocument(v1);
    expect(result.ok && result.migratedFrom).toBe(1);
    expect(result.ok && result.document.render).toEqual(portrait);
  });
});
