import { defineConfig } from '@playwright/test';
import { E2E_ORIGIN, E2E_PORT } from './e2e/origin';
// @ts-expect-error -- plain ESM helper shared with scripts/ensure-chromium.mjs
import { CHROMIUM_ARGS, findChromium } from './scripts/chromium.mjs';

export default defineConfig({
  testDir: 'e2e',
  testMatch: '**/*.spec.ts',
  outputDir: 'test-results/e2e',
  forbidOnly: !!process.env.CI,
  retries: 0,
  // Two files at a time: the suite's time is mostly one browser waiting on SwiftShader or a
  // child process (CLI, share server), so two workers halve it even on two cores (78 tests:
  // 11 min instead of 18 on this project's machine). OPTFLOWCAM_E2E_WORKERS=1 runs them one by one.
  workers: Number(process.env.OPTFLOWCAM_E2E_WORKERS ?? 2),
  timeout: 90_000,
  expect: { timeout: 15_000 },
  reporter: [['list']],
  use: {
    baseURL: E2E_ORIGIN,
    viewport: { width: 1280, height: 720 },
    screenshot: 'only-on-failure',
    launchOptions: { executablePath: findChromium() as string | undefined, args: CHROMIUM_ARGS },
  },
  webServer: {
    // The wasm core is built by `npm test` (scripts/test-all.mjs) before this runs.
    command: `npx vite --host 127.0.0.1 --port ${E2E_PORT} --strictPort --bypass-lock`,
    env: { OPTFLOWCAM_E2E: '1' },
    url: `${E2E_ORIGIN}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
