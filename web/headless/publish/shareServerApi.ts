/**
 * The share server's API, declared once for both sides: server/api.ts answers it and
 * web/browser/share/shareClient.ts calls it. Its name and version, its routes, the marker of
 * a page the server serves, and the JSON shapes of its answers. All JSON except scene bytes;
 * every route is same-origin only:
 *
 *   GET    /api/info                 service name, API version, limits (the editor's service check)
 *   GET    /api/health               200 when the database and the scene store answer, else 503 (load balancers)
 *   HEAD   /api/scenes/<sha256>      200 when the server holds the scene (a publish skips the upload)
 *   PUT    /api/scenes/<sha256>      upload a scene (raw glTF/GLB bytes; the hash must match)
 *   GET    /api/scenes/<sha256>      the scene bytes (as an attachment, sandboxed)
 *   POST   /api/shots                publish a camera document → id, link, delete token
 *   GET    /api/shots/<id>           a published shot: document, scene reference and the added parts
 *   DELETE /api/shots/<id>           delete (Authorization: Bearer <delete token>)
 *
 * A published shot's link is `/s/<id>` (the editor opens it), its player link `/s/<id>?player`
 * — not to be confused with a share link, which carries the whole document in its `#` fragment
 * (web/headless/export/share.ts) and needs no server (ARCHITECTURE.md, Glossary).
 */

export const SHARE_SERVICE_NAME = 'optflowcam-share';
export const SHARE_API_VERSION = 1;

/** The server marks the index.html it serves with this meta tag, so the editor knows without a request that Publish works there. */
export const SHARE_API_META_NAME = 'optflowcam-share-api';
export const SHARE_API_MARKER = `<meta name="${SHARE_API_META_NAME}" content="/api/">`;

export const API_INFO_PATH = '/api/info';
export const API_HEALTH_PATH = '/api/health';
export const API_SHOTS_PATH = '/api/shots';
export const apiScenePath = (sha256: string) => `/api/scenes/${sha256}`;
export const apiShotPath = (id: string) => `/api/shots/${encodeURIComponent(id)}`;

/** A published shot's link: where the editor opens it. */
export const shotPath = (id: string) => `/s/${id}`;
/** A published shot's player link: the shot alone. */
export const playerPath = (id: string) => `${shotPath(id)}?player`;

/** glTF, or a splat or point-cloud format (server/splatCheck.ts). */
export type SceneFileFormat = 'glb' | 'gltf' | 'ply' | 'spz' | 'sog' | 'pcd' | 'ksplat' | 'splat';

/** `GET /api/info`. */
export interface ShareServiceInfo {
  service: typeof SHARE_SERVICE_NAME;
  apiVersion: number;
  limits: { maxSceneBytes: number; maxDocumentBytes: number };
}

/** `GET /api/health` (200 when `status` is 'ok', else 503 with Retry-After). Each part: 'ok' or 'unreachable'. */
export interface HealthResponse {
  status: 'ok' | 'unavailable' | 'stopping';
  database: string;
  store: string;
}

/** `PUT /api/scenes/<sha256>` (201 when stored now, 200 when the server already held it). */
export interface SceneUploadResponse {
  sha256: string;
  bytes: number;
  format: SceneFileFormat;
  created: boolean;
  url: string;
}

/** `POST /api/shots` (201). */
export interface PublishResult {
  id: string;
  createdAt: string;
  url: string;
  playerUrl: string;
  deleteToken: string;
  deleteUrl: string;
}

/** `GET /api/shots/<id>`. */
export interface ShotResponse {
  id: string;
  createdAt: string;
  url: string;
  playerUrl: string;
  /** Untrusted on the client: validate with parseDocument. */
  document: unknown;
  scene: { sha256: string; format: SceneFileFormat; bytes: number; url: string } | null;
  /** The files added to the scene (`document.scene.parts`), in the same order; absent from servers before Add to scene…. */
  parts?: { sha256: string; format: SceneFileFormat; bytes: number; url: string }[];
}

/** Every refusal: a stable machine-readable code and a sentence for the user, plus details such as `maxBytes`. */
export interface ProblemResponse {
  error: { code: string; message: string; [detail: string]: unknown };
}
