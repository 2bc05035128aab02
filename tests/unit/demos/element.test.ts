// @vitest-environment happy-dom
/**
 * The <rotation-demo> element mounts its demo when it comes near the viewport and disposes it when
 * it has stayed away: a passing "out of view" report (a resize, a screenshot) keeps the demo and what
 * the student set in it. The demo module is a stand-in that counts mounts and disposals.
 */
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';

const demo = vi.hoisted(() => ({ loads: 0, mounts: 0, disposes: 0 }));
vi.mock('../../../src/demos/registry', () => ({
  loadDemo: async () => (demo.loads++, (host: HTMLElement) => {
    demo.mounts++;
    host.append(Object.assign(document.createElement('p'), { textContent: 'the demo' }));
    return { dispose: () => demo.disposes++ };
  }),
}));

/** A stand-in IntersectionObserver: the test says when the element is in or out of view. */
class FakeObserver {
  static last: FakeObserver | undefined;
  constructor(readonly callback: (entries: { isIntersecting: boolean }[]) => void) {
    FakeObserver.last = this;
  }
  observe(): void {}
  disconnect(): void {}
  report(...states: boolean[]): void {
    this.callback(states.map((isIntersecting) => ({ isIntersecting })));
  }
}

const { UNMOUNT_DELAY_MS } = await import('../../../src/demos/element');
const { FIRST_PAINT_WAIT_MS, PAINT_WAIT_MS } = await import('../../../src/ui/next-task');

let element: HTMLElement;
/** Lets the page's paint be reported (or its waits time out) and the stand-in demo's (async) load and mount finish. */
const settle = () => vi.advanceTimersByTimeAsync(FIRST_PAINT_WAIT_MS + PAINT_WAIT_MS);
/** Where the element's box is: on screen, or far below it. */
const placeAt = (top: number) => vi.spyOn(element, 'getBoundingClientRect').mockReturnValue({ top, bottom: top + 300, height: 300, left: 0, right: 800, width: 800, x: 0, y: top, toJSON: () => ({}) });

beforeEach(async () => {
  vi.useFakeTimers();
  vi.stubGlobal('IntersectionObserver', FakeObserver);
  demo.loads = 0;
  demo.mounts = 0;
  demo.disposes = 0;
  element = document.createElement('rotation-demo');
  element.setAttribute('name', 'slerp-nlerp');
  document.body.append(element);
  FakeObserver.last!.report(true);
  await settle();
});
afterEach(() => {
  element.remove();
  vi.unstubAllGlobals();
  vi.useRealTimers();
});

describe('<rotation-demo> mounting while visible', () => {
  test('mounts the demo when it comes into view', () => {
    expect(demo.mounts).toBe(1);
    expect(element.dataset.state).toBe('mounted');
    expect(element.textContent).toBe('the demo');
  });

  test('a passing "out of view" followed by "in view" keeps the same demo', async () => {
    FakeObserver.last!.report(false);
    await vi.advanceTimersByTimeAsync(UNMOUNT_DELAY_MS / 2);
    FakeObserver.last!.report(true);
    await vi.advanceTimersByTimeAsync(UNMOUNT_DELAY_MS * 3);
    expect(demo).toEqual({ loads: 1, mounts: 1, disposes: 0 });
    expect(element.dataset.state).toBe('mounted');
  });

  test('an "out of view" report while the element is still on screen does not dispose it at once', async () => {
    placeAt(100);
    FakeObserver.last!.report(true, false);
    await vi.advanceTimersByTimeAsync(UNMOUNT_DELAY_MS + 10);
    expect(demo.disposes).toBe(0);
    // The observer is trusted the second time.
    await vi.advanceTimersByTimeAsync(UNMOUNT_DELAY_MS);
    expect(demo.disposes).toBe(1);
  });

  test('staying out of view disposes the demo and shows the placeholder; coming back mounts it anew', async () => {
    placeAt(5000);
    FakeObserver.last!.report(false);
    await vi.advanceTimersByTimeAsync(UNMOUNT_DELAY_MS - 10);
    expect(demo.disposes).toBe(0);
    await vi.advanceTimersByTimeAsync(20);
    expect(demo.disposes).toBe(1);
    expect(element.dataset.state).toBe('placeholder');
    expect(element.querySelector('.rotation-demo-placeholder')).not.toBeNull();
    FakeObserver.last!.report(true);
    await settle();
    expect(demo.mounts).toBe(2);
  });

  test('asks for the demo\'s code only after the page has painted', async () => {
    const second = document.createElement('rotation-demo');
    second.setAttribute('name', 'hypersphere');
    document.body.append(second);
    FakeObserver.last!.report(true);
    await vi.advanceTimersByTimeAsync(0);
    expect(demo.loads).toBe(1); // the first element's only
    expect(second.dataset.state).toBe('placeholder');
    expect(second.querySelector('.rotation-demo-placeholder')?.textContent).toMatch(/drawing…$/);
    await settle();
    expect(demo.loads).toBe(2);
    expect(second.dataset.state).toBe('mounted');
    second.remove();
  });

  test('leaving the page disposes the demo at once', () => {
    element.remove();
    expect(demo.disposes).toBe(1);
  });
});
