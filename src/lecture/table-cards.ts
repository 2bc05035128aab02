/**
 * Wide slide tables become stacked cards on a phone (lecture.css, `.table-cards`): each body row is a
 * card, and each cell shows its column's heading above its value. This module writes those headings
 * onto the cells (`data-label`) and the heading of a row group (a `rowspan` row header such as
 * "Efficient / easy to") onto every row it covers (`data-group`), so the CSS needs no knowledge of the table.
 */

/** One cell of the table's layout grid: the element that covers it. */
type Grid = (HTMLTableCellElement | undefined)[][];

/** A cell's `rowspan` or `colspan` (1 when absent or not a positive number). */
const span = (cell: Element, name: 'rowspan' | 'colspan') => Math.max(1, Number(cell.getAttribute(name)) || 1);

/** Lays the rows out on a grid, honouring `rowspan` and `colspan` (the HTML table model, simplified). */
export function tableGrid(rows: readonly HTMLTableRowElement[]): Grid {
  const grid: Grid = rows.map(() => []);
  rows.forEach((row, r) => {
    let c = 0;
    for (const cell of row.querySelectorAll<HTMLTableCellElement>(':scope > th, :scope > td')) {
      while (grid[r]![c]) c++;
      for (let dr = 0; dr < span(cell, 'rowspan') && r + dr < rows.length; dr++) {
        for (let dc = 0; dc < span(cell, 'colspan'); dc++) grid[r + dr]![c + dc] = cell;
      }
      c += span(cell, 'colspan');
    }
  });
  return grid;
}

const textOf = (cell: Element | undefined) => (cell?.textContent ?? '').replace(/\s+/g, ' ').trim();

/**
 * Labels the body cells of `table` with their column headings and row groups, and marks the table
 * for the card layout. Tables without a header row are left as they are.
 */
export function labelTableForCards(table: HTMLTableElement): void {
  const headRows = Array.from(table.querySelectorAll<HTMLTableRowElement>(':scope > thead > tr'));
  const bodyRows = Array.from(table.querySelectorAll<HTMLTableRowElement>(':scope > tbody > tr'));
  if (headRows.length === 0 || bodyRows.length === 0) return;
  const head = tableGrid(headRows);
  const body = tableGrid(bodyRows);
  const columnLabel = (c: number) => [...new Set(head.map((row) => textOf(row[c])).filter(Boolean))].join(' · ');
  body.forEach((cells, r) => {
    const row = bodyRows[r]!;
    cells.forEach((cell, c) => {
      if (!cell || cell.tagName !== 'TD' || cell.parentElement !== row || cell.dataset.label !== undefined) return;
      const label = columnLabel(c);
      if (label) cell.dataset.label = label;
    });
    // A row header spanning several rows names a group: repeat it on each of its rows' cards.
    const group = cells.find((cell) => cell?.tagName === 'TH' && span(cell, 'rowspan') > 1);
    if (group) {
      row.dataset.group = textOf(group);
      group.classList.add('row-group');
    }
  });
  table.classList.add('table-cards');
}
