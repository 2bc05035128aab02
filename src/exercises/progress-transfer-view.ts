/**
 * The progress box of the exercise list (download the progress file, import one, a printable
 * summary) and the printable summary itself (`#/exercises?print=progress`).
 */
import exercises from 'virtual:exercises-index';
import { h } from '../ui/dom';
import type { AppContext } from '../ui/view';
import { inLms } from './learner';
import { exportProgress, importProgress, MAX_FILE_BYTES, parseProgressFile, summarize } from './progress-transfer';
import { ProgressStore } from './progress';
import { setScore } from './set-score';
import { LIMITS } from '../notation/errors';
import { quote, shorten, visibleText } from '../notation/errors';

function storage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}

const listed = () => exercises.filter((e) => !e.error).map((e) => ({ id: e.id, title: e.title }));

/** The box on the list page; `refresh` re-renders the list after an import. */
export function renderProgressTransfer(refresh: () => void): HTMLElement {
  const status = h('p', { class: 'transfer-status', role: 'status', 'aria-live': 'polite' });
  const say = (text: string, state: 'ok' | 'error') => {
    status.textContent = text;
    status.dataset.state = state;
  };

  const download = h('button', { type: 'button', class: 'exercise-button exercise-button--secondary' }, 'Download my progress');
  download.addEventListener('click', () => {
    const store = storage();
    if (!store) return say('This browser does not let the site read its storage, so there is no progress to download.', 'error');
    let file;
    try {
      file = exportProgress(store, listed());
    } catch (error) {
      // Never silently: the export reads stored data that may be anything.
      return say(`Your progress could not be put in a file (${error instanceof Error ? shorten(error.message) : 'unknown error'}).`, 'error');
    }
    const url = URL.createObjectURL(new Blob([JSON.stringify(file, null, 2)], { type: 'application/json' }));
    const link = h('a', { href: url, download: `rotations-progress-${file.exportedAt.slice(0, 10)}.json` });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
    const leftOut = file.leftOut?.length ? ` ${file.leftOut.length} damaged saved ${file.leftOut.length === 1 ? 'entry was' : 'entries were'} left out.` : '';
    say(`Downloaded the progress of ${file.exercises.filter((e) => e.status !== 'not started').length} exercises.${leftOut} Import the file on another device to continue there.`, 'ok');
  });

  const input = h('input', { type: 'file', id: 'progress-import', accept: 'application/json,.json', class: 'visually-hidden' });
  input.addEventListener('change', async () => {
    const chosen = input.files?.[0];
    input.value = '';
    if (!chosen) return;
    const store = storage();
    if (!store) return say('This browser does not let the site save progress, so nothing can be imported. Nothing was changed.', 'error');
    // The file's name is the student's (or whoever sent it): quoted cut short, invisible characters named.
    const name = quote(chosen.name);
    if (chosen.size > MAX_FILE_BYTES) return say(`${name} is far too large to be a progress file of this lecture. Nothing was changed.`, 'error');
    const parsed = parseProgressFile(await chosen.text());
    if (!parsed.ok) return say(`${name}: ${parsed.message}`, 'error');
    const result = importProgress(store, parsed.file, new Set(listed().map((e) => e.id)));
    if (!result.ok) return say(result.message, 'error');
    refresh();
    const notes = [
      result.keptLocal ? `kept this device's progress for ${result.keptLocal} (it was further ahead)` : '',
      result.unknown ? `left out ${result.unknown} not on this site` : '',
    ].filter(Boolean);
    // The list re-rendered: announce in its new box.
    document.querySelector<HTMLElement>('.transfer-status')?.replaceChildren(`Imported the progress of ${result.imported} exercises${notes.length ? `; ${notes.join('; ')}` : ''}.`);
  });

  // Inside an LMS the LMS keeps progress on every device: import would let an edited file forge a grade.
  const lms = inLms();
  return h(
    'section',
    { class: 'progress-transfer', 'aria-labelledby': 'progress-transfer-title' },
    h('h2', { id: 'progress-transfer-title' }, lms ? 'Your progress' : 'Your progress on another device'),
    h(
      'p',
      {},
      lms
        ? 'Your course (LMS) keeps your progress and grade, on any device you open it from. You can download a copy or print a summary.'
        : 'Progress is kept in this browser. Download it as a file, then import the file in another browser; or print a summary for your instructor.',
    ),
    h(
      'div',
      { class: 'transfer-actions' },
      download,
      lms ? null : h('label', { for: 'progress-import', class: 'exercise-button exercise-button--secondary' }, 'Import a progress file…'),
      lms ? null : input,
      h('a', { href: '#/exercises?print=progress' }, 'Printable summary'),
    ),
    status,
  );
}

const STATUS_TEXT = { solved: 'Solved', tried: 'Not solved yet', 'not started': 'Not started' } as const;

/** The printable summary: one row per exercise with status, score, attempts, last answers and date. */
export function renderProgressSummary(host: HTMLElement, app: AppContext): void {
  app.setTitle('Progress summary');
  const store = storage();
  const rows = store ? listed().map((e) => summarize(store, e)) : [];
  const solved = rows.filter((r) => r.status === 'solved').length;
  // The set's score by the one rule (./set-score), partial credit included, as the LMS gets it.
  const score = store ? setScore(listed().map((e) => new ProgressStore(() => store).get(e.id).progress)) : setScore([]);
  const printButton = h('button', { type: 'button', class: 'primary' }, 'Print');
  printButton.addEventListener('click', () => window.print());
  const answers = (r: (typeof rows)[number]) =>
    r.lastAnswers
      ? Object.entries(r.lastAnswers).map(([part, text]) =>
          // Stored text is shown as typed but bounded, with invisible and reordering characters made visible.
          h('div', {}, Object.keys(r.lastAnswers!).length > 1 ? `${visibleText(shorten(part, 40))}: ` : '', h('code', { dir: 'ltr' }, visibleText(shorten(text, LIMITS.maxLength)) || '(empty)')),
        )
      : ['—'];
  host.replaceChildren(
    h(
      'div',
      { class: 'exercise-sheet progress-summary' },
      h('h1', {}, 'Progress summary'),
      h('p', { class: 'sheet-note' }, `Representations of 3D rotations · printed ${new Date().toLocaleString()} · ${solved} of ${rows.length} exercises solved · score ${Math.round(score.percent)} %.`),
      h('div', { class: 'sheet-toolbar' }, printButton, h('a', { href: '#/exercises' }, 'Back to the list')),
      store
        ? h(
            'table',
            { class: 'progress-table' },
            h('thead', {}, h('tr', {}, ...['Exercise', 'Status', 'Score', 'Attempts', 'Last answer', 'Last attempt'].map((t) => h('th', { scope: 'col' }, t)))),
            h(
              'tbody',
              {},
              ...rows.map((r) =>
                h(
                  'tr',
                  { 'data-exercise': r.id },
                  h('th', { scope: 'row' }, r.title),
                  h('td', {}, STATUS_TEXT[r.status]),
                  h('td', {}, `${Math.round(r.score * 100)} %`),
                  h('td', {}, String(r.attempts)),
                  h('td', {}, ...answers(r)),
                  h('td', {}, r.lastAttempt ? new Date(r.lastAttempt).toLocaleString() : '—'),
                ),
              ),
            ),
          )
        : h('p', {}, 'This browser does not let the site read its storage, so there is no progress to show.'),
    ),
  );
}
