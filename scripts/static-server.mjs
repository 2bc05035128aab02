// A strict static file server, as real static hosts behave (nginx, GitHub Pages, python -m http.server):
// a path that names no file is a 404, never index.html. `vite preview` answers index.html for any
// missing path, which once hid a service worker that precached files the build had not written.
// Text files (scripts, styles, HTML, SVG, XML) go out gzipped to a browser that accepts it, as GitHub
// Pages, Netlify and a stock nginx with gzip on send them: what a student downloads is the gzip size.
//
// Library:  import { startStaticServer } from './scripts/static-server.mjs'
// Command:  node scripts/static-server.mjs --dir dist --port 4317 [--host 127.0.0.1] [--prefix /course/rotations/]
import { createReadStream, readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

/** Content types by extension; anything else is served as bytes. */
export const CONTENT_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
  '.xml': 'application/xml; charset=utf-8',
  '.xsd': 'application/xml; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.zip': 'application/zip',
};

/** The types sent gzipped (fonts and images are compressed already). */
export const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.json', '.webmanifest', '.xml', '.xsd', '.txt', '.svg']);

/** True when the request's Accept-Encoding allows gzip (and does not refuse it with q=0). */
export function acceptsGzip(header) {
  return String(header ?? '')
    .split(',')
    .some((part) => {
      const [coding, ...params] = part.trim().toLowerCase().split(';');
      const q = params.map((p) => p.trim()).find((p) => p.startsWith('q='));
      return (coding === 'gzip' || coding === '*') && (!q || Number(q.slice(2)) > 0);
    });
}

/** Gzipped bodies by path, kept while the file's size and mtime stay the same (a rebuild changes them). */
const gzipped = new Map();
function gzippedFile(file, stat) {
  const key = `${stat.size}:${stat.mtimeMs}`;
  const cached = gzipped.get(file);
  if (cached?.key === key) return cached.body;
  const body = gzipSync(readFileSync(file));
  gzipped.set(file, { key, body });
  return body;
}

function fileAt(path) {
  try {
    const stat = statSync(path);
    if (stat.isFile()) return path;
    if (stat.isDirectory()) {
      const index = join(path, 'index.html');
      return statSync(index).isFile() ? index : undefined;
    }
  } catch {
    // Missing: a 404 below.
  }
  return undefined;
}

/**
 * Resolves a request path to a file under `root`, or undefined (a 404): outside `prefix`, outside the
 * root (`..`), or naming no file. A directory serves its own index.html only.
 * @param {string} root absolute folder
 * @param {string} prefix URL path the folder is mounted at, starting and ending with '/'
 * @param {string} urlPath the request's path (percent-encoded)
 * @returns {string | undefined}
 */
export function resolveRequest(root, prefix, urlPath) {
  let path;
  try {
    path = decodeURIComponent(urlPath);
  } catch {
    return undefined;
  }
  if (!path.startsWith(prefix)) return undefined;
  const file = resolve(root, '.' + sep + path.slice(prefix.length));
  if (file !== root && !file.startsWith(root + sep)) return undefined;
  return fileAt(file);
}

/**
 * Starts the server; resolves once it listens. `port` 0 picks a free port.
 * @param {{ dir: string, port?: number, host?: string, prefix?: string }} options
 * @returns {Promise<{ server: import('node:http').Server, url: string, close: () => Promise<void> }>}
 */
export function startStaticServer({ dir, port = 0, host = '127.0.0.1', prefix = '/' }) {
  const root = resolve(dir);
  const mount = ('/' + prefix + '/').replace(/\/{2,}/g, '/');
  const server = createServer((req, res) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { allow: 'GET, HEAD' }).end();
      return;
    }
    const url = new URL(req.url ?? '/', 'http://host');
    const file = resolveRequest(root, mount, url.pathname);
    if (!file) {
      res.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' }).end('Not found\n');
      return;
    }
    const stat = statSync(file);
    const type = extname(file).toLowerCase();
    const headers = {
      'content-type': CONTENT_TYPES[type] ?? 'application/octet-stream',
      // Like most static hosts: the browser revalidates, so a new build is picked up at once.
      'cache-control': 'no-cache',
    };
    if (COMPRESSIBLE.has(type)) {
      headers.vary = 'accept-encoding';
      if (acceptsGzip(req.headers['accept-encoding'])) {
        const body = gzippedFile(file, stat);
        res.writeHead(200, { ...headers, 'content-encoding': 'gzip', 'content-length': body.length });
        res.end(req.method === 'HEAD' ? undefined : body);
        return;
      }
    }
    res.writeHead(200, { ...headers, 'content-length': stat.size });
    if (req.method === 'HEAD') res.end();
    else createReadStream(file).pipe(res);
  });
  return new Promise((done, fail) => {
    server.once('error', fail);
    server.listen(port, host, () => {
      const address = server.address();
      const actual = typeof address === 'object' && address ? address.port : port;
      done({
        server,
        url: `http://${host}:${actual}${mount}`,
        close: () => new Promise((closed) => server.close(() => closed())),
      });
    });
  });
}

function argument(args, name, fallback) {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && args[i + 1] !== undefined ? args[i + 1] : fallback;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const dir = argument(args, 'dir', 'dist');
  if (!fileAt(resolve(dir))) {
    console.error(`[static-server] ${dir} has no index.html: run npm run build first.`);
    process.exit(1);
  }
  const { url } = await startStaticServer({
    dir,
    port: Number(argument(args, 'port', '4317')),
    host: argument(args, 'host', '127.0.0.1'),
    prefix: argument(args, 'prefix', '/'),
  });
  console.log(`[static-server] serving ${dir} at ${url} (404 for missing files, no fallback; text gzipped)`);
}
