import { describe, expect, test } from 'vitest';
import { DEFAULT_LIMITS, parseServeArgs, parseSize } from './config';

describe('npm run serve options', () => {
  test('defaults: ./data under the working directory, port 8080, localhost, the built editor', () => {
    const parsed = parseServeArgs([], '/repo', '/work');
    expect(parsed).toMatchObject({ kind: 'run', config: { dataDir: '/work/data', port: 8080, host: '127.0.0.1', staticDir: '/repo/dist', limits: DEFAULT_LIMITS } });
  });

  test('--data, --port, --host, --max-upload, --max-document, --publish-limit, --trust-proxy', () => {
    const parsed = parseServeArgs(['--data', 'shots', '--port', '0', '--host', '0.0.0.0', '--max-upload', '50M', '--max-document', '512K', '--publish-limit', '10', '--trust-proxy'], '/repo', '/work');
    if (parsed.kind !== 'run') throw new Error(JSON.stringify(parsed));
    expect(parsed.config).toMatchObject({ dataDir: '/work/shots', port: 0, host: '0.0.0.0', trustProxy: 1 });
    expect(parsed.config.limits).toMatchObject({ maxSceneBytes: 50 * 1024 * 1024, maxDocumentBytes: 512 * 1024, publish: { burst: 60, perHour: 10 } });
  });

  test('bad options are explained', () => {
    expect(parseServeArgs(['--port', '70000'], '/r', '/w')).toEqual({ kind: 'error', message: '--port must be a whole number from 0 to 65535; got "70000".' });
    expect(parseServeArgs(['--max-upload', 'lots'], '/r', '/w')).toEqual({ kind: 'error', message: '--max-upload must be a size such as 50M or 2G; got "lots".' });
    expect(parseServeArgs(['--data'], '/r', '/w')).toEqual({ kind: 'error', message: '--data needs a value.' });
    expect(parseServeArgs(['--colour'], '/r', '/w')).toEqual({ kind: 'error', message: 'Unknown option "--colour".' });
    expect(parseServeArgs(['--help'], '/r', '/w')).toEqual({ kind: 'help' });
  });

  test('--trust-proxy N, --public-url, --database, --blobs, --shutdown-grace and their environment variables', () => {
    const parsed = parseServeArgs(['--trust-proxy', '2', '--public-url', 'https://Shots.Example.com/', '--database', 'postgres://u:p@db:5432/shots', '--blobs', 's3://scenes/team/a?endpoint=http://127.0.0.1:8333&region=eu-1', '--shutdown-grace', '5'], '/r', '/w');
    if (parsed.kind !== 'run') throw new Error(JSON.stringify(parsed));
    expect(parsed.config).toMatchObject({ trustProxy: 2, publicOrigins: ['https://shots.example.com'], database: 'postgres://u:p@db:5432/shots', shutdownGraceMs: 5000 });
    expect(parsed.config.blobs).toEqual({ bucket: 'scenes', prefix: 'team/a/', endpoint: 'http://127.0.0.1:8333', region: 'eu-1' });
    const env = { OPTFLOWCAM_DATABASE: 'postgresql://db/x', OPTFLOWCAM_BLOBS: 's3://b', OPTFLOWCAM_PUBLIC_URL: 'https://a.example, http://b.example:8080' };
    const fromEnv = parseServeArgs([], '/r', '/w', env);
    if (fromEnv.kind !== 'run') throw new Error(JSON.stringify(fromEnv));
    expect(fromEnv.config).toMatchObject({ trustProxy: 0, database: 'postgresql://db/x', blobs: { bucket: 'b', prefix: '', endpoint: undefined, region: 'us-east-1' }, publicOrigins: ['https://a.example', 'http://b.example:8080'] });
    expect(parseServeArgs(['--database', 'mysql://u:secret@h/db'], '/r', '/w')).toEqual({ kind: 'error', message: expect.stringContaining('"mysql://u:***@h/db"') });
    expect(parseServeArgs(['--blobs', 'http://bucket'], '/r', '/w')).toMatchObject({ kind: 'error', message: expect.stringContaining('--blobs must be an s3://') });
    expect(parseServeArgs(['--blobs', 's3://b?endpoint=ftp://x'], '/r', '/w')).toMatchObject({ kind: 'error', message: expect.stringContaining('endpoint must be an http://') });
    expect(parseServeArgs(['--public-url', 'shots.example.com'], '/r', '/w')).toMatchObject({ kind: 'error', message: expect.stringContaining('--public-url must be an http://') });
    expect(parseServeArgs(['--trust-proxy', '0'], '/r', '/w')).toMatchObject({ kind: 'error' });
    expect(parseServeArgs(['--trust-proxy', '--port', '1'], '/r', '/w')).toMatchObject({ kind: 'run', config: { trustProxy: 1, port: 1 } });
  });

  test('sizes', () => {
    expect([parseSize('1024'), parseSize('1k'), parseSize('1.5M'), parseSize('2 GiB'), parseSize('0'), parseSize('-1M'), parseSize('1T')]).toEqual([1024, 1024, 1.5 * 1024 * 1024, 2 * 1024 ** 3, undefined, undefined, undefined]);
  });
});
