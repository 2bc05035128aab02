// @vitest-environment happy-dom
import { describe, expect, test } from 'vitest';
import { labelTableForCards } from '../../../src/lecture/table-cards';

function table(html: string): HTMLTableElement {
  const holder = document.createElement('div');
  holder.innerHTML = html;
  return holder.querySelector('table')!;
}

describe('labelTableForCards', () => {
  test('each body cell is labelled with its column heading, spans included', () => {
    const t = table(`<table>
      <thead><tr><th colspan="2">1/2</th><th>3x3 Matrix</th><th>Euler Angles</th></tr></thead>
      <tbody>
        <tr><th colspan="2">Space efficient?</th><td>9 scalars</td><td>3 scalars</td></tr>
        <tr><th rowspan="2">Efficient / easy to</th><th>Apply</th><td>9 products</td><td>not directly</td></tr>
        <tr><th>Invert</th><td>transpose</td><td>negate and reverse</td></tr>
      </tbody></table>`);
    labelTableForCards(t);
    expect(t.classList.contains('table-cards')).toBe(true);
    const labels = [...t.querySelectorAll('td')].map((td) => `${td.dataset.label}: ${td.textContent}`);
    expect(labels).toEqual([
      '3x3 Matrix: 9 scalars',
      'Euler Angles: 3 scalars',
      '3x3 Matrix: 9 products',
      'Euler Angles: not directly',
      '3x3 Matrix: transpose',
      'Euler Angles: negate and reverse',
    ]);
  });

  test('a row header spanning rows names the group on every row it covers', () => {
    const t = table(`<table>
      <thead><tr><th colspan="2"></th><th>A</th></tr></thead>
      <tbody>
        <tr><th colspan="2">Alone</th><td>1</td></tr>
        <tr><th rowspan="2">Group</th><th>first</th><td>2</td></tr>
        <tr><th>second</th><td>3</td></tr>
      </tbody></table>`);
    labelTableForCards(t);
    expect([...t.querySelectorAll('tbody > tr')].map((r) => (r as HTMLElement).dataset.group ?? null)).toEqual([null, 'Group', 'Group']);
    expect(t.querySelector('th[rowspan]')!.classList.contains('row-group')).toBe(true);
  });

  test('a Markdown table (one header row) gets its headings; a table without a header is left alone', () => {
    const md = table('<table><thead><tr><th>From → to</th><th>Formula</th></tr></thead><tbody><tr><td>axis → q</td><td>q = …</td></tr></tbody></table>');
    labelTableForCards(md);
    expect([...md.querySelectorAll('td')].map((td) => td.dataset.label)).toEqual(['From → to', 'Formula']);
    const bare = table('<table><tbody><tr><td>1</td><td>2</td></tr></tbody></table>');
    labelTableForCards(bare);
    expect(bare.classList.contains('table-cards')).toBe(false);
    expect(bare.querySelector('td')!.dataset.label).toBeUndefined();
  });
});
