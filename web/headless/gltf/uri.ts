/**
 * What a `uri` in a glTF file points at, decided without resolving it against any location:
 * embedded data, a file beside the glTF (a relative path), or anything else (a web address,
 * an absolute path, another scheme) — which the editor never loads.
 */

export type UriKind = 'data' | 'relative' | 'external';

const SCHEME = /^[a-z][a-z0-9+.-]*:/i;

export function uriKind(uri: string): UriKind {
  if (/^data:/i.test(uri)) return 'data';
  // A scheme (https:, blob:, file:, C:), protocol-relative //host, or a host-absolute /path.
  if (SCHEME.test(uri) || uri.startsWith('/') || uri.startsWith('\\')) return 'external';
  return 'relative';
}

/**
 * The path a relative URI names, relative to the folder of the glTF file (`base`, '' or
 * 'a/b'): percent-decoded, `\` read as `/` (some exporters write Windows separators), `.` and
 * `..` applied; `undefined` when it leaves the top of the chosen folder or cannot be decoded.
 */
export function resolveRelative(uri: string, base: string): string | undefined {
  let path: string;
  try {
    path = decodeURIComponent(uri.split(/[?#]/)[0]!);
  } catch {
    return undefined;
  }
  const parts = base === '' ? [] : base.split('/');
  for (const segment of path.replace(/\\/g, '/').split('/')) {
    if (segment === '' || segment === '.') continue;
    if (segment === '..') {
      if (parts.length === 0) return undefined;
      parts.pop();
    } else parts.push(segment);
  }
  return parts.length > 0 ? parts.join('/') : undefined;
}

/** The last path segment (a file name). */
export function baseName(path: string): string {
  return path.slice(path.lastIndexOf('/') + 1);
}

/** The folder of a path ('' at the top). */
export function dirName(path: string): string {
  const slash = path.lastIndexOf('/');
  return slash < 0 ? '' : path.slice(0, slash);
}
