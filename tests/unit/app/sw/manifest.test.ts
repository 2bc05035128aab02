import { describe, expect, it } from 'vitest';
import { courseCacheName, courseCachesToDelete, isHashedAsset, isLegacyCacheName, outdatedCourseCaches, parseCourseCacheName } from '../../../../src/app/sw/manifest';

const A = 'http://host/a/';
const ROOT = 'http://host/';

describe('course cache names', () => {
  it('carry the scope and version, and read back', () => {
    expect(courseCacheName(A, '0123456789ab')).toBe('rotations-course-0123456789ab-http://host/a/');
    expect(parseCourseCacheName(courseCacheName(A, '0123456789ab'))).toEqual({ scope: A, version: '0123456789ab' });
    expect(parseCourseCacheName('rotations-precache-v2-http://host/a/')).toBeUndefined();
  });

  it('are outdated only for their own scope, compared whole, and another version', () => {
    const names = [
      courseCacheName(A, 'old'),
      courseCacheName(A, 'new'),
      courseCacheName(ROOT, 'old'), // the root's: its scope is a prefix of /a/'s
      courseCacheName('http://host/a/b/', 'old'), // a deeper scope: /a/ is a prefix of it
      'rotations-precache-v2-http://host/a/',
      'other-site-cache',
    ];
    expect(outdatedCourseCaches(names, A, 'new')).toEqual([courseCacheName(A, 'old')]);
    expect(outdatedCourseCaches(names, ROOT, 'new')).toEqual([courseCacheName(ROOT, 'old')]);
  });

  it('of other builds go all at once one tab is open and the course is complete, else the newest other stays', () => {
    const names = [courseCacheName(A, 'v1'), courseCacheName(ROOT, 'v1'), courseCacheName(A, 'v2'), courseCacheName(A, 'v3')];
    expect(courseCachesToDelete(names, A, 'v3', { tabs: 1, complete: true })).toEqual([courseCacheName(A, 'v1'), courseCacheName(A, 'v2')]);
    expect(courseCachesToDelete(names, A, 'v3', { tabs: 2, complete: true })).toEqual([courseCacheName(A, 'v1')]);
    expect(courseCachesToDelete(names, A, 'v3', { tabs: 1, complete: false })).toEqual([courseCacheName(A, 'v1')]);
    expect(courseCachesToDelete([courseCacheName(A, 'v3')], A, 'v3', { tabs: 0, complete: true })).toEqual([]);
  });

  it('tell the hand-written worker\'s caches from workbox\'s and ours', () => {
    expect(isLegacyCacheName('rotations-207b7749e2cf')).toBe(true);
    expect(isLegacyCacheName('rotations-precache-v2-http://host/')).toBe(false);
    expect(isLegacyCacheName(courseCacheName(ROOT, '207b7749e2cf'))).toBe(false);
  });
});

describe('hashed assets', () => {
  it('are the files under the scope\'s assets/ folder', () => {
    expect(isHashedAsset('http://host/a/assets/index-AAAAAAAA.js', A)).toBe(true);
    expect(isHashedAsset('http://host/a/index.html', A)).toBe(false);
    expect(isHashedAsset('http://host/assets/index-AAAAAAAA.js', A)).toBe(false);
  });
});
