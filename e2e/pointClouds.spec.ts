/**
 * Point clouds as scenes (issue 18): a .ply (binary, f64 positions 1e7 units from the origin)
 * and a .pcd (binary_compressed) open with Open scene… and render — the sphere's red top and blue
 * bottom are on screen, "Point size" appears, the POI of Add keyframe lands on the points through
 * their k-d tree — and a truncated file and a file with the wrong extension give their messages
 * and keep the scene. Fixtures: a sphere of 8000 points written by python's plyfile and pypcd4
 * (scripts/fixtures/point-clouds.py). Screenshots are kept under test-results/points/.
 */
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { EditorPage, expect, test } from './fixtures';
import { screenshotImage, type Image } from './pixels';
import { collectErrors, openSceneFile } from './sceneFiles';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const FIXTURES = join(ROOT, 'e2e/fixtures/points');
const OUT = join(ROOT, 'test-results', 'points');
mkdirSync(OUT, { recursive: true });
/** The sphere's centre in each file and its radius. */
const SPHERES = { 'sphere.ply': [1e7, 0, 1e7], 'sphere.pcd': [0, 0, 0] } as const;
const RADIUS = 2;


/** Shares of the canvas in the sphere's red and blue. */
function sphereShares(image: Image): { red: number; blue: number } {
  let red = 0;
  let blue = 0;
  const n = image.width * image.height;
  for (let i = 0; i < n; i++) {
    const [r, g, b] = [image.rgba[4 * i]!, image.rgba[4 * i + 1]!, image.rgba[4 * i + 2]!];
    if (r > 150 && r > g + 80 && r > b + 80) red++;
    else if (b > 150 && b > r + 80 && b > g + 60) blue++;
  }
  return { red: red / n, blue: blue / n };
}

async function shoot(editor: EditorPage, name: string): Promise<Image> {
  await editor.nextFrame();
  return (await screenshotImage(editor.canvas, join(OUT, `${name}.png`))).image;
}

test('a .ply and a .pcd point cloud open with Open scene…, render, show Point size and take the POI', async ({ editor }) => {
  test.setTimeout(180_000);
  const errors = collectErrors(editor.page);
  for (const [name, centre] of Object.entries(SPHERES)) {
    await openSceneFile(editor, join(FIXTURES, name));
    await expect(editor.status).toContainText(`Opened "${name}"`, { timeout: 60_000 });
    expect((await editor.document()).scene).toMatchObject({ kind: 'file', name });
    const shares = sphereShares(await shoot(editor, name.replace('.', '_')));
    console.log(`${name}: ${JSON.stringify(shares)}`);
    expect(shares.red, `${name}: red top`).toBeGreaterThan(0.01);
    expect(shares.blue, `${name}: blue bottom`).toBeGreaterThan(0.01);
    await expect(editor.page.getByRole('slider', { name: 'Point size' })).toBeVisible();
    // Framed on the cloud, the ray through the screen centre meets the front of the sphere.
    const before = await editor.keyframeCount();
    await editor.button('Add keyframe').click();
    await expect.poll(() => editor.keyframeCount()).toBe(before + 1);
    const keys = (await editor.document()).keyframes;
    const poi = keys.reduce((a, b) => (b.time > a.time ? b : a)).poi;
    const fromCentre = Math.hypot(poi[0] - centre[0], poi[1] - centre[1], poi[2] - centre[2]);
    expect(fromCentre / RADIUS, `${name}: POI ${poi.join(', ')} on the sphere`).toBeGreaterThan(0.9);
    expect(fromCentre / RADIUS).toBeLessThan(1.02);
  }
  expect(errors).toEqual([]);
});

test('a truncated point cloud and a point cloud with the wrong extension say so and keep the scene', async ({ editor }) => {
  test.setTimeout(120_000);
  const errors = collectErrors(editor.page);
  await openSceneFile(editor, join(FIXTURES, 'sphere.pcd'));
  await expect(editor.status).toContainText('Opened "sphere.pcd"', { timeout: 60_000 });
  const ply = readFileSync(join(FIXTURES, 'sphere.ply'));
  const truncated = join(OUT, 'cut.ply');
  writeFileSync(truncated, ply.subarray(0, ply.length - 50_000));
  await openSceneFile(editor, truncated);
  await expect(editor.status).toContainText('Could not open the scene "cut.ply"', { timeout: 30_000 });
  await expect(editor.status).toContainText('truncated');
  await expect(editor.status).toContainText('The current scene is unchanged.');
  const wrong = join(OUT, 'scan.ply');
  copyFileSync(join(FIXTURES, 'sphere.pcd'), wrong);
  await openSceneFile(editor, wrong);
  await expect(editor.status).toContainText('Could not open the scene "scan.ply"', { timeout: 30_000 });
  expect((await editor.document()).scene).toMatchObject({ kind: 'file', name: 'sphere.pcd' });
  const kept = sphereShares(await shoot(editor, 'kept-after-errors'));
  expect(kept.red).toBeGreaterThan(0.01);
  expect(errors).toEqual([]);
});
