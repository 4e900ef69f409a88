/** Helpers shared by the specs that open scene files (splats, point clouds) as a user does. */
import type { Page } from '@playwright/test';
import type { EditorPage } from './fixtures';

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
