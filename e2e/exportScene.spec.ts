/**
 * Export… → glTF with "Include scene": one .glb with the sample's meshes and our animated
 * camera. Checked as its users would: the Khronos validator (0 errors), and three.js'
 * GLTFLoader + AnimationMixer in the browser playing the camera along the editor's path
 * while the scene's meshes are there.
 */
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';
import type { Download } from '@playwright/test';
import { test, expect } from './fixtures';

test('Include scene: meshes and the camera animation in one .glb that validates and plays', async ({ editor }) => {
  const page = editor.page;
  await editor.button('Export…').click();
  const dialog = page.getByRole('dialog', { name: 'Export camera path' });
  await dialog.getByRole('radio', { name: /glTF binary/ }).check();
  await dialog.getByRole('checkbox', { name: 'Include scene' }).check();
  const [file] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Download' }).click()]);
  const bytes = readFileSync((await (file as Download).path())!);
  await expect(editor.status).toContainText('with the scene');

  const report = await validator.validateBytes(new Uint8Array(bytes));
  expect(report.issues.numErrors, JSON.stringify(report.issues.messages.filter((m) => m.severity === 0).slice(0, 5))).toBe(0);
  const length = bytes.readUInt32LE(12);
  const json = JSON.parse(bytes.toString('utf8', 20, 20 + length)) as { meshes?: unknown[]; cameras: unknown[]; animations: { channels: unknown[] }[]; images?: unknown[] };
  expect(json.meshes?.length ?? 0, 'the tabletop meshes').toBeGreaterThan(5);
  expect(json.cameras).toHaveLength(1);
  expect(json.animations.at(-1)!.channels).toHaveLength(3);
  // The tabletop's lights: the key and the fill (aimed as on screen), and its hemisphere light
  // as two directional stand-ins — none dropped, none with "direction may be lost".
  const lights = (json as { extensions?: { KHR_lights_punctual?: { lights: { type: string; name?: string }[] } } }).extensions?.KHR_lights_punctual?.lights ?? [];
  expect(lights.map((l) => l.type), 'exported light types').toEqual(['directional', 'directional', 'directional', 'directional']);
  expect(lights.filter((l) => /\((sky|ground)\)$/.test(l.name ?? '')), 'the hemisphere stand-ins').toHaveLength(2);
  await expect(editor.status).not.toContainText('direction may be lost');
  await expect(editor.status).not.toContainText('Only directional');

  // three.js, as an app would load the file: GLTFLoader, then AnimationMixer.
  const samples = await editor.samples();
  const times = [0, 5, 10];
  const played = await page.evaluate(async ({ data, times }) => {
    const helper = '/e2e/browser/playGltf.ts';
    const { playCamera } = (await import(/* @vite-ignore */ helper)) as typeof import('./browser/playGltf');
    return playCamera(data, times);
  }, { data: [...bytes], times });
  expect(played.meshes).toBeGreaterThan(5);
  expect(played.cameras).toBe(1);
  // The editor's display samples are at 60 per second from t = 0 (stride 13, eye at 1–3).
  for (const [k, t] of times.entries()) {
    const eye = played.eyes[k]!;
    const i = Math.round(t * (samples.length / 13 - 1) / 15);
    const want = samples.slice(13 * i + 1, 13 * i + 4);
    expect(Math.hypot(...eye.map((c, k) => c - want[k]!)), `eye at ${t} s`).toBeLessThan(0.05);
  }
});
