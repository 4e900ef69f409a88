/**
 * Uneven keyframe times (issue 10 item 1): a path the spline cannot represent
 * is explained with the keyframes' labels, nothing non-finite is drawn, and
 * Redistribute times repairs it.
 */
import { expect, test } from './fixtures';

test('keyframes 1e-5 s apart next to 1 s: a clear message naming them, no path drawn, Redistribute times fixes it', async ({ editor }, testInfo) => {
  const doc = await editor.document();
  expect(doc.keyframes.length).toBeGreaterThanOrEqual(3);
  const keys = doc.keyframes.slice(0, 3).map((k, i) => ({ ...k, time: [0, 1e-5, 1][i]! }));
  const uneven = { ...doc, keyframes: keys };
  const [chooser] = await Promise.all([editor.page.waitForEvent('filechooser'), editor.button('Import JSON').click()]);
  await chooser.setFiles({ name: 'uneven.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(uneven)) });
  const message = /keyframes A and B are 1e-5 s apart but their neighbours 1 s: the spline overshoots/;
  await expect(editor.status).toContainText(message);
  await expect(editor.page.getByText(/Cannot be computed:/)).toContainText(message);
  expect(await editor.samples()).toEqual([]);
  // The keyframe list tells the two close times apart.
  await expect(editor.options().nth(0)).toHaveAccessibleName('Keyframe A at 0.00000 s');
  await expect(editor.options().nth(1)).toHaveAccessibleName('Keyframe B at 0.00001 s');
  await expect(editor.options().nth(2)).toHaveAccessibleName('Keyframe C at 1.00 s');
  await editor.nextFrame();
  await editor.page.screenshot({ path: testInfo.outputPath('uneven-refused.png') });
  // Spaced by distance, the same keyframes give a finite path.
  await editor.button('Redistribute times').click();
  await expect(editor.status).toContainText(/Keyframe times redistributed/);
  await expect.poll(async () => (await editor.samples()).length).toBeGreaterThan(0);
  const samples = await editor.samples();
  expect(samples.every(Number.isFinite)).toBe(true);
  await editor.nextFrame();
  await editor.page.screenshot({ path: testInfo.outputPath('redistributed.png') });
});
