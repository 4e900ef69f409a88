import { expect, test } from '@playwright/test';

// The page loads without errors and the wasm core answers from the browser.
test('the editor page loads and the wasm core samples a path in the browser', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await expect(page).toHaveTitle(/OptFlowCam/);

  const result = await page.evaluate(async () => {
    // Vite serves the facade module as-is in development.
    const facade = (await import('/web/headless/core/index.ts' as string)) as typeof import('../web/headless/core/index');
    const core = await facade.loadCore();
    const key = (id: string, time: number, z: number) => ({
      id, time, poi: [0, 0, 0] as [number, number, number], eyeOffset: [0, 1, z] as [number, number, number],
      up: [0, 1, 0] as [number, number, number], fov: 45, origin: 'user' as const,
    });
    const settings = { method: 'optflowcam' as const, parametrization: 'centripetal' as const, rho: Math.SQRT2, fps: 30, aspect: 16 / 9 };
    const samples = core.sampleUniform([key('a', 0, 5), key('b', 2, 5e6)], settings, 100);
    let message = '';
    try {
      core.sampleUniform([key('a', 0, 5), key('b', 0, 6)], settings, 10);
    } catch (e) {
      message = (e as Error).message;
    }
    return { length: samples.length, finite: Array.from(samples).every(Number.isFinite), lastZ: samples[99 * 13 + 3], message };
  });
  expect(result.length).toBe(100 * 13);
  expect(result.finite).toBe(true);
  expect(result.lastZ).toBeCloseTo(5e6, 3);
  expect(result.message).toMatch(/strictly increase/);
  expect(errors).toEqual([]);
});
