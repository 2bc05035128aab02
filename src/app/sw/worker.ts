/**
 * The site's service worker (bundled by build/offline-plugin.ts into sw.js, with the build's lists
 * on its first line). Built on Workbox 7:
 * - at install it precaches only the shell (index.html, the entry script and style, their woff2 fonts);
 * - every other same-scope GET is cached as it is used (cache-first: the files are hashed), into this
 *   build's course cache, and the page may ask for the rest of the course in small batches;
 * - pages load network-first and fall back to the precached index.html offline;
 * - a new version waits (no skipWaiting of its own) until the page's "Reload" asks for it, so the old
 *   worker keeps serving open tabs from the old version's caches;
 * - caches are named by the worker's scope, and cleanup deletes only this scope's caches of other
 *   builds, all of them once one tab is open and this build's course is complete (until then the
 *   newest other build's stays: its tabs find their files, and unchanged files are copied from it).
 */
import { clientsClaim, setCacheNameDetails, type WorkboxPlugin } from 'workbox-core';
import { addPlugins, getCacheKeyForURL, matchPrecache, precacheAndRoute } from 'workbox-precaching';
import { NavigationRoute, registerRoute } from 'workbox-routing';
import { CacheFirst } from 'workbox-strategies';
import { CACHE_PREFIX, courseCacheName, courseCachesToDelete, isHashedAsset, isLegacyCacheName, outdatedCourseCaches, type OfflineManifest } from './manifest';
import type { CacheFilesResult, CourseStatus, WorkerRequest } from './protocol';

declare const self: ServiceWorkerGlobalScope & { __ROTATIONS_OFFLINE: OfflineManifest };

const { version, shell, course } = self.__ROTATIONS_OFFLINE;
const scope = self.registration.scope;
const COURSE_CACHE = courseCacheName(scope, version);
/** How long a page request may take before the cached page is shown (a hall's weak Wi-Fi). */
const NAVIGATION_TIMEOUT_MS = 5000;

// Workbox's cache names end with the scope already; the prefix tells this site's caches apart.
setCacheNameDetails({ prefix: CACHE_PREFIX });

/**
 * Hashed files never change under their name, so the browser's HTTP cache may answer without asking
 * the server: the files the page loaded before the worker controlled it are cached without a second
 * download (the host's `no-cache` would otherwise refetch each in full, as it sends no validators).
 */
const hashedFromHttpCache: WorkboxPlugin = {
  requestWillFetch: async ({ request }) => (isHashedAsset(request.url, scope) ? new Request(request, { cache: 'force-cache' }) : request),
};

// Pages first, so a navigation is network-first even to the precached index.html (routes match in order).
registerRoute(
  new NavigationRoute(async ({ request }) => {
    const cached = () => matchPrecache('index.html');
    const network = fetch(request);
    const slow = new Promise<Response | undefined>((done) => setTimeout(() => void cached().then(done), NAVIGATION_TIMEOUT_MS));
    try {
      return await Promise.race([network, slow.then((page) => page ?? network)]);
    } catch {
      return (await cached()) ?? Response.error();
    }
  }),
);

addPlugins([hashedFromHttpCache]);
precacheAndRoute(shell);

/**
 * A hashed file this build's cache lacks may be in this scope's cache of another build: a file that did
 * not change between builds is not downloaded again, and a tab of the old build that this worker took
 * over (Reload in another tab) still finds its files. Copied into this build's cache when found.
 */
const earlierBuilds: WorkboxPlugin = {
  cachedResponseWillBeUsed: async ({ request, cachedResponse }) => {
    if (cachedResponse || !isHashedAsset(request.url, scope)) return cachedResponse;
    for (const name of outdatedCourseCaches(await caches.keys(), scope, version)) {
      const hit = await (await caches.open(name)).match(request, { ignoreVary: true });
      if (!hit) continue;
      await (await caches.open(COURSE_CACHE)).put(request, hit.clone());
      return hit;
    }
    return null;
  },
};

const courseFiles = new CacheFirst({
  cacheName: COURSE_CACHE,
  // The static host may answer 'Vary: Origin' or 'Accept-Encoding'; module scripts send an Origin header.
  matchOptions: { ignoreVary: true },
  plugins: [earlierBuilds, hashedFromHttpCache],
});
registerRoute(({ url }) => url.href.startsWith(scope), courseFiles);

async function courseStatus(): Promise<CourseStatus> {
  const cache = await caches.open(COURSE_CACHE);
  const cached = new Set((await cache.keys()).map((request) => request.url));
  const missing = course.filter((entry) => {
    const href = new URL(entry.url, scope).href;
    return !cached.has(href) && getCacheKeyForURL(href) === undefined;
  });
  return { version, totalFiles: course.length, totalBytes: course.reduce((sum, entry) => sum + entry.bytes, 0), missing };
}

async function cacheFiles(urls: readonly string[], event: ExtendableEvent): Promise<CacheFilesResult> {
  const hrefs = urls.map((url) => new URL(url, scope).href).filter((href) => href.startsWith(scope));
  const results = await Promise.allSettled(
    hrefs.map(async (href) => {
      if (getCacheKeyForURL(href) !== undefined) return; // precached at install
      // handleAll: the response, and the cache write, which ends after the response is handed back.
      const [response, written] = courseFiles.handleAll({ event, request: new Request(href, { credentials: 'same-origin' }) });
      const { ok, status } = await response;
      await written;
      if (!ok) throw new Error(`${href}: ${status}`);
    }),
  );
  const failed = hrefs.filter((_, i) => results[i].status === 'rejected');
  return { cached: hrefs.length - failed.length, failed };
}

self.addEventListener('message', (event) => {
  const data = event.data as WorkerRequest | undefined;
  const reply = (answer: unknown) => event.ports[0]?.postMessage(answer);
  switch (data?.type) {
    case 'SKIP_WAITING':
      void self.skipWaiting();
      break;
    case 'COURSE_STATUS':
      event.waitUntil(courseStatus().then(reply).then(deleteOutdatedCaches));
      break;
    case 'CACHE_FILES':
      event.waitUntil(cacheFiles(data.urls, event).then(reply));
      break;
  }
});

/**
 * This scope's caches of other builds (src/app/sw/manifest.ts says which, when), and the per-origin
 * caches of the worker before Workbox that held this scope's files. Not workbox's cleanupOutdatedCaches:
 * it matches the scope as a substring, so the worker at `/` would delete the caches of one at `/a/`.
 */
async function deleteOutdatedCaches(): Promise<void> {
  const names = await caches.keys();
  const tabs = (await self.clients.matchAll({ type: 'window', includeUncontrolled: true })).filter((tab) => tab.url.startsWith(scope));
  const complete = (await courseStatus()).missing.length === 0;
  const legacy = await Promise.all(
    names.filter(isLegacyCacheName).map(async (name) => ((await (await caches.open(name)).match(scope + 'index.html', { ignoreVary: true })) ? name : undefined)),
  );
  const outdated = [...courseCachesToDelete(names, scope, version, { tabs: tabs.length, complete }), ...legacy.filter((name): name is string => name !== undefined)];
  await Promise.all(outdated.map((name) => caches.delete(name)));
}

self.addEventListener('activate', (event) => event.waitUntil(deleteOutdatedCaches()));
// The first worker takes the page that registered it at once, so what that page loads next is cached.
// An update never gets here before the page asks (SKIP_WAITING), or every tab of the old version closed.
clientsClaim();
