import { defineConfig, mergeConfig } from 'vitest/config';
import { playwright } from '@vitest/browser-playwright';
import viteConfig from './vite.config.ts';
import { mouseDown, mouseMove, mousePath, mouseUp, mainThreadTime, processCpu, profile, reducedMotion, touchPath } from './tests/support/commands.ts';
import { chromiumArgs, chromiumPath } from './tests/support/chromium.ts';
import { collectGarbage, heapRetainers } from './tests/support/heap-retainers.ts';

/** Headless Chromium through Playwright, for component tests and browser benchmarks. */
const browserTest = {
  globalSetup: ['tests/support/require-chromium.ts'],
  testTimeout: 30_000,
  browser: {
    enabled: true,
    headless: true,
    provider: playwright({ launchOptions: { executablePath: chromiumPath(), args: chromiumArgs } }),
    instances: [{ browser: 'chromium' as const }],
    commands: { mousePath, mouseMove, mouseDown, mouseUp, touchPath, processCpu, mainThreadTime, reducedMotion, heapRetainers, collectGarbage, profile },
    viewport: { width: 1280, height: 900 },
  },
};

export default mergeConfig(
  viteConfig,
  defineConfig({
    test: {
      projects: [
        {
          extends: true,
          test: {
            name: 'node',
            include: ['tests/**/*.test.ts'],
            exclude: ['tests/**/*.browser.test.ts', 'tests/e2e/**', 'node_modules/**'],
            environment: 'node',
            setupFiles: ['tests/support/fast-check-seed.ts'],
            // Properties that take 0.4 s alone take several seconds on a loaded 2-core machine; a
            // timeout is a failure to finish, not a speed check (speed is for npm run bench).
            testTimeout: 30_000,
          },
        },
        {
          extends: true,
          test: { name: 'browser', include: ['tests/**/*.browser.test.ts'], ...browserTest },
        },
        {
          // Browser benchmarks (npm run bench): frames per second and CPU per frame, printed, never asserted.
          extends: true,
          test: { name: 'browser-bench', include: ['tests/bench/**/*.browser-bench.ts'], ...browserTest, testTimeout: 300_000 },
        },
        {
          // The responsiveness check of issue 21 (npm run check:responsive): no main-thread task over
          // 200 ms in the heavy scenes. Not in npm test: with software WebGL a frame's drawing is a
          // main-thread task, and the heaviest scenes take 120–200 ms here, so it passes only on a quiet machine.
          extends: true,
          test: { name: 'responsive', include: ['tests/perf/**/*.perf.ts'], ...browserTest, testTimeout: 300_000 },
        },
        {
          extends: true,
          test: {
            name: 'e2e',
            include: ['tests/e2e/**/*.test.ts'],
            environment: 'node',
            globalSetup: ['tests/support/require-chromium.ts', 'tests/e2e/build-and-serve.ts'],
            testTimeout: 60_000,
            hookTimeout: 180_000,
          },
        },
      ],
    },
  }),
);
