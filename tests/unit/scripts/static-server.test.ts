/**
 * The strict static server of the e2e tests and the site benchmark: 404 for a missing file (no
 * index.html fallback), and text sent gzipped to a browser that accepts it, as static hosts do.
 */
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { request } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
// @ts-expect-error plain ES module without types
import { acceptsGzip, startStaticServer } from '../../../scripts/static-server.mjs';

const SCRIPT = `export const greeting = ${JSON.stringify('hello '.repeat(500))};\n`;
let dir = '';
let server: { url: string; close(): Promise<void> };

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'static-server-'));
  writeFileSync(join(dir, 'index.html'), '<!doctype html><title>t</title>');
  writeFileSync(join(dir, 'app.js'), SCRIPT);
  writeFileSync(join(dir, 'font.woff2'), Buffer.from([0x77, 0x4f, 0x46, 0x32, 1, 2, 3]));
  server = await startStaticServer({ dir });
});
afterAll(async () => {
  await server.close();
  rmSync(dir, { recursive: true, force: true });
});

/** A raw request (no automatic decompression, unlike fetch). */
function get(path: string, headers: Record<string, string> = {}, method = 'GET'): Promise<{ status: number; headers: Record<string, string | string[] | undefined>; body: Buffer }> {
  return new Promise((done, fail) => {
    const req = request(new URL(path, server.url), { method, headers }, (res) => {
      const chunks: Buffer[] = [];
      res.on('data', (c: Buffer) => chunks.push(c));
      res.on('end', () => done({ status: res.statusCode ?? 0, headers: res.headers, body: Buffer.concat(chunks) }));
    });
    req.on('error', fail);
    req.end();
  });
}

describe('static-server', () => {
  test('a script goes out gzipped when the browser accepts gzip, and decodes to the file', async () => {
    const res = await get('app.js', { 'accept-encoding': 'gzip, deflate, br' });
    expect(res.status).toBe(200);
    expect(res.headers['content-encoding']).toBe('gzip');
    expect(res.headers.vary).toBe('accept-encoding');
    expect(Number(res.headers['content-length'])).toBe(res.body.length);
    expect(res.body.length).toBeLessThan(SCRIPT.length / 10);
    expect(gunzipSync(res.body).toString()).toBe(SCRIPT);
  });

  test('without gzip in Accept-Encoding (or with q=0) the file goes out as it is', async () => {
    const cases: Record<string, string>[] = [{}, { 'accept-encoding': 'br' }, { 'accept-encoding': 'gzip;q=0, br' }];
    for (const headers of cases) {
      const res = await get('app.js', headers);
      expect(res.headers['content-encoding'], JSON.stringify(headers)).toBeUndefined();
      expect(res.body.toString()).toBe(SCRIPT);
    }
  });

  test('a font is never gzipped (woff2 is compressed already)', async () => {
    const res = await get('font.woff2', { 'accept-encoding': 'gzip' });
    expect(res.headers['content-encoding']).toBeUndefined();
    expect(res.headers['content-type']).toBe('font/woff2');
    expect([...res.body]).toEqual([0x77, 0x4f, 0x46, 0x32, 1, 2, 3]);
  });

  test('HEAD gives the gzipped length and no body; a missing file is a 404, not index.html', async () => {
    const head = await get('app.js', { 'accept-encoding': 'gzip' }, 'HEAD');
    const full = await get('app.js', { 'accept-encoding': 'gzip' });
    expect(head.headers['content-length']).toBe(full.headers['content-length']);
    expect(head.body.length).toBe(0);
    const missing = await get('no-such.js', { 'accept-encoding': 'gzip' });
    expect(missing.status).toBe(404);
    expect(missing.body.toString()).not.toContain('<!doctype html>');
  });

  test('acceptsGzip reads the header as browsers write it', () => {
    expect(acceptsGzip('gzip, deflate, br, zstd')).toBe(true);
    expect(acceptsGzip('GZIP')).toBe(true);
    expect(acceptsGzip('*')).toBe(true);
    expect(acceptsGzip('br;q=1.0, gzip;q=0.5')).toBe(true);
    expect(acceptsGzip('gzip;q=0')).toBe(false);
    expect(acceptsGzip('identity')).toBe(false);
    expect(acceptsGzip(undefined)).toBe(false);
  });
});
