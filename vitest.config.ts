import { defineConfig } from 'vitest/config';

// Unit tests live next to their modules in web/ (and server/, cli/); e2e/ is Playwright's.
export default defineConfig({
  test: {
    include: ['web/**/*.test.ts', 'server/**/*.test.ts', 'cli/**/*.test.ts'],
    exclude: ['e2e/**', 'node_modules/**', 'dist/**'],
    environment: 'node',
    testTimeout: 60_000,
  },
});
