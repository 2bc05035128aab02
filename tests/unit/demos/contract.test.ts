// @vitest-environment happy-dom
/**
 * The demo contract: the layout labelled from meta, the deep link's problems shown in a note and in
 * the description, and dispose in one order (timelines, the demo's clean-ups, then the layout).
 */
import { afterEach, describe, expect, test } from 'vitest';
import { defineDemo } from '../../../src/demos/contract';
import { defineMeta } from '../../../src/demos/meta-types';
import { readNumberIn } from '../../../src/demos/link-values';

const meta = defineMeta('fixture', {
  slide: 40, title: 'A fixture demo', label: 'Fixture demo',
  description: 'A test fixture: one number n, shown in the description.',
  tryThis: 'Set n to 7 and watch the description.',
  tryThisBy: { key: 'mode', lines: { big: 'n is big now: set it back.' } },
  placeholder: [20, 20, 20],
  keys: { n: '0…10' },
});

const log: string[] = [];
const fixture = defineDemo({
  meta,
  state: {
    defaults: () => ({ n: 1 }),
    parse(query) {
      const problems: string[] = [];
      if ('try' in query) problems.push('the state saw the slide\'s Try-this line');
      const n = readNumberIn(query, 'n', 0, 10, problems) ?? 1;
      return { state: { n, mode: n > 5 ? 'big' : 'small' }, problems };
    },
  },
  layout: { classes: ['demo-fixture'] },
  build(ctx) {
    ctx.describe(`n is ${ctx.state.n}.`);
    const button = document.createElement('button');
    ctx.layout.controls.append(button);
    ctx.timeline({ button, labels: { play: 'Play', pause: 'Pause' }, step: () => true, frames: () => () => log.push('timeline stopped'), onStop: () => log.push('timeline onStop') });
    ctx.onDispose(() => log.push('first clean-up'));
    ctx.onDispose(() => log.push('second clean-up'));
    button.addEventListener('click', () => ctx.showTryFor('big'));
  },
});

afterEach(() => {
  document.body.replaceChildren();
  log.length = 0;
});

async function mounted(state: Record<string, string>) {
  const host = document.createElement('div');
  document.body.append(host);
  const handle = await fixture.mount(host, { embedded: false, state });
  return { host, handle };
}

describe('defineDemo', () => {
  test('shows the Try-this line first in the demo: the general line, the line for the state, or the slide\'s own', async () => {
    const line = (host: HTMLElement) => host.querySelector('section.demo > .demo-try:first-child')?.textContent;
    expect(line((await mounted({})).host)).toBe('Try this: Set n to 7 and watch the description.');
    expect(line((await mounted({ n: '7' })).host)).toBe('Try this: n is big now: set it back.');
    const slide = await mounted({ try: ' Only on this slide. ', n: '7' });
    expect(line(slide.host)).toBe('Try this: Only on this slide.');
    // The slide's line is not state: the demo's parser never sees it, and a change of mode keeps it.
    expect(slide.host.querySelector('[role="note"]')).toBeNull();
    slide.host.querySelector('button:not(.demo-describe)')!.dispatchEvent(new Event('click'));
    expect(line(slide.host)).toBe('Try this: Only on this slide.');
    const own = (await mounted({})).host;
    own.querySelector<HTMLButtonElement>('.demo-controls button')!.click();
    expect(line(own)).toBe('Try this: n is big now: set it back.');
  });

  test('lays the demo out under its label and describes the state read from the link', async () => {
    const { host } = await mounted({ n: '7' });
    const root = host.querySelector('section.demo')!;
    expect(root.getAttribute('aria-label')).toBe('Fixture demo');
    expect(root.classList.contains('demo-fixture')).toBe(true);
    expect(root.getAttribute('data-demo')).toBe('fixture');
    expect(host.querySelector('.demo-description')!.textContent).toBe('n is 7.');
    expect(host.querySelector('[role="note"]')).toBeNull();
  });

  test('a bad link value is ignored: a note says so, and so does the description', async () => {
    const { host } = await mounted({ n: 'many' });
    expect(host.querySelector('[role="note"]')!.textContent).toBe('Ignored in the link: n="many" is not a number from 0 to 10.');
    expect(host.querySelector('.demo-description')!.textContent).toBe('n is 1. Ignored in the link: n="many" is not a number from 0 to 10.');
  });

  test('a 200 000-character link value is echoed cut to 80 characters, in the note and the description', async () => {
    const { host } = await mounted({ n: '9'.repeat(200_000) });
    const note = host.querySelector('[role="note"]')!.textContent!;
    expect(note).toBe(`Ignored in the link: n="${'9'.repeat(79)}…" is not a number from 0 to 10.`);
    expect(host.querySelector('.demo-description')!.textContent).toBe(`n is 1. ${note}`);
  });

  test('an invisible or reordering character in a link value is named, not echoed', async () => {
    const { host } = await mounted({ n: '1\u202e0' });
    expect(host.querySelector('[role="note"]')!.textContent).toBe('Ignored in the link: n="1⟨U+202E⟩0" is not a number from 0 to 10.');
  });

  test('dispose stops the timeline first, runs the clean-ups last-first, then removes the layout', async () => {
    const { host, handle } = await mounted({});
    host.querySelector('button')!.click(); // play
    expect(host.querySelector('button')!.getAttribute('aria-pressed')).toBe('true');
    handle.dispose();
    expect(log).toEqual(['timeline stopped', 'timeline onStop', 'second clean-up', 'first clean-up']);
    expect(host.children).toHaveLength(0);
    handle.dispose();
    expect(log).toHaveLength(4);
  });
});

describe('defineDemo and the 3D stage', () => {
  const state = { defaults: () => ({}), parse: () => ({ state: {}, problems: [] }) };

  test('ctx.createStage calls the createStage the demo handed over, on the layout\'s figure', async () => {
    const figures: HTMLElement[] = [];
    const createStage = ((figure: HTMLElement) => (figures.push(figure), { dispose: () => log.push('stage disposed') })) as never;
    const demo = defineDemo({ meta, state, createStage, build: (ctx) => void ctx.createStage({ label: 'x' }) });
    const host = document.body.appendChild(document.createElement('div'));
    const handle = await demo.mount(host, { embedded: false, state: {} });
    expect(figures).toEqual([host.querySelector('.demo-figure')]);
    handle.dispose();
    expect(log).toEqual(['stage disposed']);
  });

  test('a createStage with prepare opens the context in one task and builds the demo in the next', async () => {
    const createStage = Object.assign((() => (log.push('stage created'), { dispose: () => {} })) as never, {
      prepare: () => log.push('prepared'),
    });
    const demo = defineDemo({ meta, state, createStage, build: (ctx) => (log.push('build'), void ctx.createStage({ label: 'x' })) });
    const host = document.body.appendChild(document.createElement('div'));
    let taskRan = false;
    setTimeout(() => (taskRan = true), 0); // queued before the mount's own task
    const mounting = demo.mount(host, { embedded: false, state: {} });
    expect(log).toEqual(['prepared']);
    expect(host.children).toHaveLength(0); // nothing built in this task
    const handle = await mounting;
    expect(taskRan).toBe(true);
    expect(log).toEqual(['prepared', 'build', 'stage created']);
    handle.dispose();
  });

  test('an async build runs each part after ctx.step() in a task of its own, and its demo takes no input until it has ended', async () => {
    let root: HTMLElement | null = null;
    const demo = defineDemo({
      meta, state,
      async build(ctx) {
        root = ctx.layout.root;
        const button = document.createElement('button');
        button.addEventListener('click', () => log.push('clicked'));
        ctx.layout.controls.append(button);
        log.push('part 1');
        await ctx.step();
        log.push('part 2');
      },
    });
    const host = document.body.appendChild(document.createElement('div'));
    setTimeout(() => log.push('a task between the parts'), 0);
    const mounting = demo.mount(host, { embedded: false, state: {}, onLayout: () => log.push(`layout in the host: ${host.querySelector('.demo') !== null}`) });
    expect(log).toEqual(['layout in the host: true', 'part 1']);
    expect(root!.inert).toBe(true); // a click on the half-built demo reaches no handler
    expect(root!.classList.contains('demo--building')).toBe(true); // its panel is not shown
    const handle = await mounting;
    expect(log).toEqual(['layout in the host: true', 'part 1', 'a task between the parts', 'part 2']);
    expect(root!.inert).toBe(false);
    expect(root!.classList.contains('demo--building')).toBe(false);
    host.querySelector('button:not(.demo-describe)')!.dispatchEvent(new Event('click'));
    expect(log).toContain('clicked');
    handle.dispose();
  });

  test('a 3D figure says "drawing" from its first stage on, until the build has ended and the stage has drawn', async () => {
    let drawn!: () => void;
    const firstFrame = new Promise<void>((resolve) => (drawn = resolve));
    const createStage = (() => ({ firstFrame, dispose: () => {} })) as never;
    let figure: HTMLElement | null = null;
    const pictureDuringBuild: string[] = [];
    const demo = defineDemo({
      meta, state, createStage,
      async build(ctx) {
        figure = ctx.layout.figure;
        ctx.createStage({ label: 'x' });
        pictureDuringBuild.push(figure.dataset.picture ?? 'none');
        drawn(); // a frame drawn before the build has ended does not end the note
        await ctx.step();
        await Promise.resolve();
        pictureDuringBuild.push(figure.dataset.picture ?? 'none');
      },
    });
    const host = document.body.appendChild(document.createElement('div'));
    const handle = await demo.mount(host, { embedded: false, state: {} });
    expect(pictureDuringBuild).toEqual(['drawing', 'drawing']);
    await new Promise((resolve) => setTimeout(resolve, 0));
    expect(figure!.dataset.picture).toBe('drawn');
    handle.dispose();
  });

  test('a build that fails half-way leaves nothing behind: its stage is freed and its layout removed', async () => {
    const createStage = (() => ({ firstFrame: Promise.resolve(), dispose: () => log.push('stage disposed') })) as never;
    const demo = defineDemo({
      meta, state, createStage,
      async build(ctx) {
        ctx.createStage({ label: 'x' });
        await ctx.step();
        throw new Error('the scene could not be made');
      },
    });
    const host = document.body.appendChild(document.createElement('div'));
    await expect(demo.mount(host, { embedded: false, state: {} })).rejects.toThrow('the scene could not be made');
    expect(log).toEqual(['stage disposed']);
    expect(host.children).toHaveLength(0);
  });

  test('a demo that asks for a stage without handing over createStage gets a message that says what to add', async () => {
    const demo = defineDemo({ meta, state, build: (ctx) => void ctx.createStage({ label: 'x' }) });
    const host = document.body.appendChild(document.createElement('div'));
    await expect(async () => demo.mount(host, { embedded: false, state: {} })).rejects.toThrow(
      'Demo "fixture": ctx.createStage needs defineDemo({ createStage }), imported from scene/stage.',
    );
  });
});
