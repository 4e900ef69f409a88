/** Helpers shared by the specs that open scene files (splats, point clouds) as a user does. */
import type { Page } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';
import type { EditorPage } from './fixtures';
import type { Image } from './pixels';

/** Collects the page's uncaught errors from now on (the list fills as they happen). */
export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  return errors;
}

/** Opens a scene file through Open scene… and its file chooser. */
export async function openSceneFile(editor: EditorPage, path: string): Promise<void> {
  const chooser = editor.page.waitForEvent('filechooser');
  await editor.button('Open scene…').click();
  await (await chooser).setFiles(path);
}

/** The box: centre and half size (the ball has radius 1 around the origin). */
export const BOX_CENTRE = [3, 0, 0] as const;
export const BOX_HALF = 0.6;

/** Writes a green box of half size BOX_HALF at BOX_CENTRE (its node's translation) as a .glb at `path` (glTF-Transform). */
export async function writeGreenBox(path: string): Promise<void> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const h = BOX_HALF;
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const sign of [-1, 1]) {
      const [u, v] = [(axis + 1) % 3, (axis + 2) % 3];
      const base = positions.length / 3;
      for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
        const p = [0, 0, 0];
        p[axis] = sign * h;
        p[u] = a! * h;
        p[v] = b! * h;
        positions.push(...p);
        const n = [0, 0, 0];
        n[axis] = sign;
        normals.push(...n);
      }
      indices.push(...(sign > 0 ? [base, base + 1, base + 2, base, base + 2, base + 3] : [base, base + 2, base + 1, base, base + 3, base + 2]));
    }
  }
  const primitive = doc
    .createPrimitive()
    .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setArray(new Float32Array(positions)).setBuffer(buffer))
    .setAttribute('NORMAL', doc.createAccessor().setType('VEC3').setArray(new Float32Array(normals)).setBuffer(buffer))
    .setIndices(doc.createAccessor().setType('SCALAR').setArray(new Uint16Array(indices)).setBuffer(buffer))
    .setMaterial(doc.createMaterial('green').setBaseColorFactor([0.05, 0.8, 0.1, 1]).setMetallicFactor(0).setRoughnessFactor(0.8).setDoubleSided(true));
  const node = doc.createNode('green-box').setMesh(doc.createMesh('box').addPrimitive(primitive)).setTranslation([...BOX_CENTRE]);
  doc.createScene('scene').addChild(node);
  writeFileSync(path, await new NodeIO().writeBinary(doc));
}

/** Shares of an image in the splat ball's orange and the green box's green. */
export function orangeAndGreen(image: Image): { orange: number; green: number } {
  let orange = 0;
  let green = 0;
  const n = image.width * image.height;
  for (let i = 0; i < n; i++) {
    const [r, g, b] = [image.rgba[4 * i]!, image.rgba[4 * i + 1]!, image.rgba[4 * i + 2]!];
    if (r > 150 && r > g + 40 && g > b + 20) orange++;
    else if (g > 90 && g > r + 60 && g > b + 60) green++;
  }
  return { orange: orange / n, green: green / n };
}
