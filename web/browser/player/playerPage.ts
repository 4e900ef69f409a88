/**
 * The page behind a player link: `?player#doc=v1.…` (a share link, web/headless/export/share.ts) or
 * `/s/<id>?player` (a shot published to the share server: document and scene file). It
 * reads the shot and hands it to startPlayer; a damaged or empty link gets an error card
 * with the way to the editor.
 */
import { decodeShareFragment, isShareFragment } from '../../headless/export/share';
import { loadPublishedShot, shotIdFromPath } from '../share/publishedShot';
import { ShareApiError } from '../share/shareClient';
import { UserFacingError } from '../ui/errorCard';
import { startPlayer, type PlayerHandle, type PlayerOptions } from './startPlayer';

/** What the page's address asks the player to play. */
async function shotFromLocation(): Promise<PlayerOptions> {
  const id = shotIdFromPath(window.location.pathname);
  if (id) {
    const shot = await loadPublishedShot(id).catch((error: unknown) => {
      if (!(error instanceof ShareApiError)) throw error;
      if (error.status === 404) throw new UserFacingError('This shot does not exist (or was deleted)', `There is no published shot "${id}" on this server.`, 'Check the link, or ask its sender for a new one.');
      throw new UserFacingError('The shot could not be opened', error.message, 'Reload the page to try again.');
    });
    return { document: shot.document, scene: shot.sceneFile, parts: shot.partFiles.map((p) => p.file), editorUrl: `${window.location.origin}/s/${id}` };
  }
  const hash = window.location.hash;
  if (!isShareFragment(hash)) {
    throw new UserFacingError('No shot in this link', 'A player link carries the shot after "#doc=" (or is a /s/… link of a share server); this one has none.', 'Ask for the link again, or open the editor.');
  }
  const decoded = decodeShareFragment(hash);
  if (!decoded.ok) throw new UserFacingError('The player link is damaged', decoded.message, 'Ask for the link again, or open the editor.');
  return { document: decoded.document };
}

/** Plays the shot of the page's address in `host`. */
export async function startPlayerPage(host: HTMLElement): Promise<PlayerHandle> {
  document.title = 'OptFlowCam — player';
  const handle = await startPlayer(host, await shotFromLocation());
  (window as { __optflowcamPlayer?: PlayerHandle }).__optflowcamPlayer = handle;
  return handle;
}
