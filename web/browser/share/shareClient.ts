/**
 * The browser's client of the share server's API (declared in
 * web/headless/publish/shareServerApi.ts, served by server/api.ts), same-origin only: the
 * service check, scene existence and upload (XMLHttpRequest, for upload progress), publishing,
 * reading a shot and its scene (with download progress), deleting with the token. Every
 * failure becomes a {@link ShareApiError} whose message is the server's sentence, or says the
 * server could not be reached.
 */
import {
  API_INFO_PATH,
  API_SHOTS_PATH,
  apiScenePath,
  apiShotPath,
  SHARE_API_META_NAME,
  SHARE_API_VERSION,
  SHARE_SERVICE_NAME,
  type ProblemResponse,
  type PublishResult,
  type ShareServiceInfo,
  type ShotResponse,
} from '../../headless/publish/shareServerApi';

export type { PublishResult, ShareServiceInfo, ShotResponse };

export type Progress = (done: number, total: number) => void;

export class ShareApiError extends Error {
  constructor(
    message: string,
    readonly status: number,
    readonly code: string,
  ) {
    super(message);
    this.name = 'ShareApiError';
  }
}

/** The share server marks the index.html it serves with this meta tag (server/staticFiles.ts). */
const SHARE_API_META = `meta[name="${SHARE_API_META_NAME}"]`;

/**
 * The share service behind this page, or null (static hosting, `npm start`, vite dev). Pages
 * without the share server's marker make no request at all. Never throws.
 */
export async function detectShareService(): Promise<ShareServiceInfo | null> {
  if (!document.querySelector(SHARE_API_META)) return null;
  try {
    const response = await fetch(API_INFO_PATH, { headers: { Accept: 'application/json' }, cache: 'no-store' });
    if (!response.ok || !(response.headers.get('content-type') ?? '').startsWith('application/json')) return null;
    const info = (await response.json()) as Partial<ShareServiceInfo>;
    if (info.service !== SHARE_SERVICE_NAME || info.apiVersion !== SHARE_API_VERSION) return null;
    const limits = info.limits;
    if (!limits || !(limits.maxSceneBytes > 0) || !(limits.maxDocumentBytes > 0)) return null;
    return info as ShareServiceInfo;
  } catch {
    return null;
  }
}

async function errorOf(response: Response): Promise<ShareApiError> {
  let message = `The share server answered ${response.status} ${response.statusText}.`;
  let code = 'http-error';
  try {
    const body = (await response.json()) as Partial<ProblemResponse>;
    if (typeof body.error?.message === 'string') message = body.error.message;
    if (typeof body.error?.code === 'string') code = body.error.code;
  } catch {
    // Not a JSON answer (a proxy's error page): keep the status line.
  }
  return new ShareApiError(message, response.status, code);
}

async function call(url: string, init: RequestInit): Promise<Response> {
  let response: Response;
  try {
    response = await fetch(url, { ...init, cache: 'no-store', credentials: 'same-origin' });
  } catch (error) {
    if ((error as Error).name === 'AbortError') throw error;
    throw new ShareApiError('The share server cannot be reached; check the connection and that the server is running.', 0, 'unreachable');
  }
  if (!response.ok) throw await errorOf(response);
  return response;
}

export async function hasScene(sha256: string): Promise<boolean> {
  try {
    await call(apiScenePath(sha256), { method: 'HEAD' });
    return true;
  } catch (error) {
    if (error instanceof ShareApiError && error.status === 404) return false;
    throw error;
  }
}

/** Uploads a scene file under its hash, reporting bytes sent. Rejects with an AbortError when `signal` aborts. */
export function uploadScene(file: Blob, sha256: string, onProgress: Progress, signal: AbortSignal): Promise<void> {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open('PUT', apiScenePath(sha256));
    xhr.setRequestHeader('Content-Type', 'application/octet-stream');
    xhr.upload.onprogress = (event) => onProgress(event.loaded, event.lengthComputable ? event.total : file.size);
    xhr.onload = () => {
      if (xhr.status === 200 || xhr.status === 201) return resolve();
      const response = new Response(xhr.responseText, { status: xhr.status, statusText: xhr.statusText, headers: { 'content-type': xhr.getResponseHeader('content-type') ?? '' } });
      void errorOf(response).then(reject);
    };
    xhr.onerror = () => reject(new ShareApiError('The upload was interrupted: the share server cannot be reached, or it closed the connection.', 0, 'unreachable'));
    xhr.onabort = () => reject(new DOMException('The upload was cancelled.', 'AbortError'));
    signal.addEventListener('abort', () => xhr.abort(), { once: true });
    xhr.send(file);
  });
}

export async function publishDocument(json: string, signal: AbortSignal): Promise<PublishResult> {
  const response = await call(API_SHOTS_PATH, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: json, signal });
  return (await response.json()) as PublishResult;
}

export async function fetchShot(id: string): Promise<ShotResponse> {
  const response = await call(apiShotPath(id), { headers: { Accept: 'application/json' } });
  return (await response.json()) as ShotResponse;
}

/** Downloads a scene, reporting bytes received. */
export async function fetchScene(url: string, expectedBytes: number, onProgress: Progress): Promise<ArrayBuffer> {
  const response = await call(url, {});
  if (!response.body) return response.arrayBuffer();
  const out = new Uint8Array(expectedBytes);
  const reader = response.body.getReader();
  let received = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    if (received + value.length > expectedBytes) throw new ShareApiError(`The scene is larger than the ${expectedBytes} bytes the server announced.`, 0, 'bad-scene');
    out.set(value, received);
    received += value.length;
    onProgress(received, expectedBytes);
  }
  if (received !== expectedBytes) throw new ShareApiError(`The scene download ended after ${received} of ${expectedBytes} bytes.`, 0, 'bad-scene');
  return out.buffer;
}

export async function deleteShot(id: string, token: string): Promise<void> {
  await call(apiShotPath(id), { method: 'DELETE', headers: { Authorization: `Bearer ${token}` } });
}
