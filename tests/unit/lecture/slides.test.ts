import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { mathFontsOf, parseSlideFile, readSlideSources, renderSlide } from '../../../build/lecture-plugin';
import { renderTex } from '../../../build/markdown';
import { DEMO_NAMES } from '../../../src/demos/names';
import { REPO_ROOT, SEED_NUMBERS, SEED_PATH, parseSeed, readSeed } from './seed';

const SLIDES_DIR = join(REPO_ROOT, 'src/lecture/slides');
const sources = readSlideSources(SLIDES_DIR);
const byNumber = new Map(sources.map((s) => [s.n, s]));
const seed = readSeed();

/** Every $…$ and $$…$$ formula of a Markdown text, display ones first so `$$` is not read as two `$`. */
function formulas(markdown: string): { tex: string; display: boolean }[] {
  const out: { tex: string; display: boolean }[] = [];
  const withoutCode = markdown.replace(/```[\s\S]*?```/g, '').replace(/`[^`\n]*`/g, '');
  const rest = withoutCode.replace(/\$\$([\s\S]+?)\$\$/g, (_, tex: string) => {
    out.push({ tex: tex.trim(), display: true });
    return ' ';
  });
  for (const m of rest.matchAll(/\$((?:\\.|[^\\$])+?)\$/g)) out.push({ tex: m[1].trim(), display: false });
  return out;
}

/**
 * Deliberate differences from the seed's titles: the deck showed the engine's logo where the text
 * extraction left a gap (slides 72–73 name their engines).
 */
const ENGINE_IN_TITLE: Record<number, string> = { 72: 'Unity', 73: 'Unreal Engine' };

describe('the slide content files', () => {
  test('the seed parser finds every numbered slide of the seed', () => {
    const parsed = parseSeed('## A\n\n- x\n\n40\n\n### B\n\n41\n\n\n67\n');
    expect(parsed.map((s) => [s.n, s.title])).toEqual([
      [40, 'A'],
      [41, 'B'],
      [67, undefined],
    ]);
  });

  test('every slide number of the seed has a content file', () => {
    const numbers = seed ? seed.map((s) => s.n) : SEED_NUMBERS;
    if (seed) expect(numbers).toEqual(SEED_NUMBERS);
    const missing = numbers.filter((n) => !byNumber.has(n));
    expect(missing, 'seed slides without src/lecture/slides/<n>.md').toEqual([]);
  });

  test('the only slides beyond the seed are the bridging ones, each marked added', () => {
    const extra = sources.filter((s) => !SEED_NUMBERS.includes(s.n));
    for (const s of extra) expect(s.added, `slide ${s.n} is not in the seed, so it must say added: true`).toBe(true);
    // A seed slide whose content was lost (67, a picture) is rebuilt: added and reconstructed; the others are the deck's own.
    for (const s of sources.filter((x) => SEED_NUMBERS.includes(x.n))) expect(s.added, `slide ${s.n} is in the seed`).toBe(s.reconstructed);
    expect(sources.filter((s) => s.reconstructed).map((s) => s.n)).toEqual([67]);
    expect(extra.map((s) => s.n)).toEqual(expect.arrayContaining([44, 45, 46]));
    for (const s of extra) expect([44, 45, 46, 49, 61, 64, 65]).toContain(s.n);
  });

  test.skipIf(!seed)(`each content file's title matches the seed's title (seed: ${SEED_PATH})`, () => {
    for (const s of seed!) {
      const mine = byNumber.get(s.n)!;
      if (s.title === undefined) {
        // A picture-only slide (67): the seed has no title to keep; ours must still have one.
        expect(mine.title.length, `slide ${s.n}`).toBeGreaterThan(0);
        continue;
      }
      const engine = ENGINE_IN_TITLE[s.n];
      const expected = engine ? s.title.replace(/^Rotations in\b/, `Rotations in ${engine}`) : s.title;
      expect(mine.title, `title of slide ${s.n}`).toBe(expected);
    }
  });

  test.runIf(!seed)('the seed file is absent, so the title comparison is skipped', () => {
    console.info(`Seed not found at ${SEED_PATH}: title comparison skipped.`);
    expect(seed).toBeUndefined();
  });

  test('the bridging slides 44–46 introduce i, j, k and Hamilton\'s rule before slide 47 uses them', () => {
    const before47 = sources.filter((s) => s.n < 47).map((s) => s.body).join('\n');
    expect(before47).toContain('i^2 = j^2 = k^2 = ijk = -1');
    expect(byNumber.get(44)!.body).toContain('i^2 = j^2 = k^2 = ijk = -1');
    for (const unit of ['ij = k', 'jk = i', 'ki = j', 'ji = -k']) expect(byNumber.get(45)!.body).toContain(unit);
    expect(byNumber.get(46)!.body).toContain('(\\vec{v}, d)');
  });

  test.each(sources.map((s) => [s.n, s] as const))('every formula of slide %i renders with KaTeX throwOnError', (_, s) => {
    const all = [...formulas(s.body), ...formulas(s.notes)];
    for (const { tex, display } of all) {
      expect(() => renderTex(tex, display), `slide ${s.n}: $${tex}$`).not.toThrow();
    }
    const rendered = renderSlide(s);
    expect(rendered.html).not.toContain('katex-error');
    // Each formula found above is in the output as MathML for screen readers.
    expect((rendered.html.match(/<math /g) ?? []).length).toBeGreaterThanOrEqual(formulas(s.body).length);
  });

  test('every slide has speaker notes and no second h1', () => {
    for (const s of sources) {
      expect(s.notes.length, `slide ${s.n} has no "Note:" section`).toBeGreaterThan(20);
      expect(renderSlide(s).html).not.toMatch(/<h1[\s>]/);
    }
  });

  test('the demos are embedded where their idea appears', () => {
    const expected: Record<number, string[]> = {
      43: ['complex-plane'],
      53: ['rotate-point'],
      54: ['rotate-point'],
      56: ['double-cover'],
      57: ['hypersphere'],
      58: ['slerp-nlerp', 'hypersphere'],
      62: ['gimbal-lock'],
      63: ['playground'],
      68: ['playground'],
      69: ['gizmos'],
      70: ['gizmos'],
      71: ['gizmos'],
    };
    for (const [n, names] of Object.entries(expected)) {
      const found = [...byNumber.get(Number(n))!.body.matchAll(/<rotation-demo name="([^"]+)"/g)].map((m) => m[1]);
      expect(found, `demos on slide ${n}`).toEqual(names);
    }
    for (const s of sources) {
      for (const m of s.body.matchAll(/<rotation-demo name="([^"]+)"/g)) expect(DEMO_NAMES).toContain(m[1]);
    }
  });

  test('slide 59 embeds each of its exercises', () => {
    const ids = [...byNumber.get(59)!.body.matchAll(/<rotation-exercise name="([^"]+)"/g)].map((m) => m[1]);
    expect(ids).toEqual(['turnabout', 'turnabout-apply', 'identity', 'identity-other', 'left-90', 'left-45', 'left-45-nlerp', 'left-45-verify']);
  });

  test('slides 50–52 place the product table, the step-by-step derivation and the calculator', () => {
    expect(byNumber.get(50)!.body).toContain('<quaternion-product-table mode="units">');
    expect(byNumber.get(51)!.body).toContain('<quaternion-product-table mode="terms">');
    const s52 = byNumber.get(52)!.body;
    expect(s52).toContain('<quaternion-product-table mode="groups">');
    expect(s52).toContain('<lecture-steps>');
    expect(s52).toContain('<quaternion-calculator>');
    expect(renderSlide(byNumber.get(52)!).html).toMatch(/<lecture-steps>\s*<ol>/);
  });

  test('the recap tables keep the seed\'s cells word for word', () => {
    const s62 = byNumber.get(62)!.body;
    for (const cell of ['9 scalars', '3 scalars (even small int!)', '9 products (3 dot products)', 'super easy transpose, 3 swaps', 'matrix multiplication (9 dots)', 'easy to do... bad result', '?!?', 'Free extra skew + scale!', '<b>GIMBAL LOCK</b>'])
      expect(s62).toContain(cell);
    const s63 = byNumber.get(63)!.body;
    for (const cell of ['4 scalars (or 3) (but precision needed)', 'to matrix? + trigonometry', 'easy 2 quat product', 'super easy flip axis or angle', 'super easy flip imaginary or real part', 'super easy: 1 quat product', 'easy + best result', 'easy + good result (except angular speed)', 'sometimes', 'not really', '<b>two representations for each rotation</b> (flip all → no effect) (for different reasons)'])
      expect(s63).toContain(cell);
  });

  test('the Italian asides of the seed are kept', () => {
    expect(byNumber.get(59)!.body).toContain('(ita: «*un dietrofront*»');
    expect(byNumber.get(48)!.body).toContain('«Coniugate»');
  });

  test.skipIf(!seed)('the seed\'s bullet lines survive in the content files (ignoring layout and math spacing)', () => {
    const norm = (t: string) => t.replace(/\*\*|\*|<\/?b>|<\/?i>|\\$/gm, '').replace(/\s+/g, '');
    for (const s of seed!) {
      const mine = norm(byNumber.get(s.n)!.body);
      const bullets = s.text.split('\n').filter((l) => /^\s*- /.test(l)).map((l) => l.replace(/^\s*- /, ''));
      for (const b of bullets) expect(mine, `slide ${s.n}: "${b}"`).toContain(norm(b));
    }
  });
});

describe('slide file format errors are clear', () => {
  test('a file without front matter names the fix', () => {
    expect(() => parseSlideFile('## Hi\n', '/x/41.md')).toThrow(/41\.md: missing front matter/);
  });
  test('a missing title is reported', () => {
    expect(() => parseSlideFile('---\nadded: true\n---\nbody', '/x/41.md')).toThrow(/needs a non-empty "title:"/);
  });
  test('reconstructed must be a boolean on an added slide', () => {
    expect(() => parseSlideFile('---\ntitle: A\nreconstructed: true\n---\n', '/x/41.md')).toThrow(/add "added: true" too/);
    expect(() => parseSlideFile('---\ntitle: A\nadded: true\nreconstructed: 1\n---\n', '/x/41.md')).toThrow(/"reconstructed:" must be true or false/);
    expect(parseSlideFile('---\ntitle: A\nadded: true\nreconstructed: true\n---\n', '/x/41.md').reconstructed).toBe(true);
  });
  test('an unknown key and a non-boolean added are reported', () => {
    expect(() => parseSlideFile('---\ntitle: A\ncolour: red\n---\n', '/x/41.md')).toThrow(/unknown front-matter key\(s\): colour/);
    expect(() => parseSlideFile('---\ntitle: A\nadded: yes please\n---\n', '/x/41.md')).toThrow(/"added:" must be true or false/);
  });
  test('a level-1 heading in the body is refused (the title is the h1)', () => {
    expect(() => parseSlideFile('---\ntitle: A\n---\n# Big\n', '/x/41.md')).toThrow(/level-1 heading/);
  });
  test('an unknown demo name is refused with the list of names', () => {
    expect(() => parseSlideFile('---\ntitle: A\n---\n<rotation-demo name="teapot"></rotation-demo>\n', '/x/41.md')).toThrow(/unknown demo.*complex-plane/);
  });
  test('a bad formula names the file and the formula', () => {
    const s = parseSlideFile('---\ntitle: A\n---\n$\\frac{1$\n', '/x/41.md');
    expect(() => renderSlide(s, '/x/41.md')).toThrow(/41\.md: cannot render formula/);
  });
  test('notes after a "Note:" line are split off, and tables get a scroll container', () => {
    const s = parseSlideFile('---\ntitle: A\n---\n| a | b |\n| - | - |\n| 1 | 2 |\n\nNote:\nSay hi.\n', '/x/41.md');
    expect(s.notes).toBe('Say hi.');
    const r = renderSlide(s);
    expect(r.html).toMatch(/<div class="table-scroll"[^>]*tabindex="0"><table>/);
    expect(r.notesHtml).toContain('Say hi.');
    expect(r.html).not.toContain('Say hi.');
  });
});

test('the slides directory holds only <n>.md slide files (anything else would be silently ignored)', () => {
  const stray = readdirSync(SLIDES_DIR).filter((f) => !/^\d+\.md$/.test(f));
  expect(stray).toEqual([]);
});

describe('the KaTeX fonts a slide is listed with (mathFontsOf)', () => {
  const rendered = (body: string) => {
    const slide = renderSlide(parseSlideFile(`---\ntitle: T\n---\n${body}\n`, '99.md'));
    return mathFontsOf(slide.titleHtml + slide.html);
  };

  test('prose without math needs neither face', () => {
    expect(rendered('Rotations compose; **order** matters.')).toEqual([]);
  });

  test('digits and operators need the main face only; a variable needs the math italic too', () => {
    expect(rendered('Half a turn is $180 + 0$ degrees.')).toEqual(['main']);
    expect(rendered('A unit quaternion has $|q| = 1$.')).toEqual(['main', 'math-italic']);
  });

  test('every slide with a formula is listed with the main face; slides without none', () => {
    for (const source of sources) {
      const slide = renderSlide(source);
      const fonts = mathFontsOf(slide.titleHtml + slide.html);
      expect(fonts.includes('main'), `slide ${source.n}`).toBe(formulas(source.body).length > 0 || /\$/.test(source.title));
    }
  });
});
