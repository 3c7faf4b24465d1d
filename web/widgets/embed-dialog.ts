// The labs' "Embed" button: a small dialog with the HTML snippet for the current state, read-only
// in a textarea, and a Copy button.

let dialog: HTMLDialogElement | undefined;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Record<string, unknown> = {}): HTMLElementTagNameMap[K] {
  return Object.assign(document.createElement(tag), props);
}

function getDialog(): { dialog: HTMLDialogElement; text: HTMLTextAreaElement; status: HTMLElement } {
  if (!dialog) {
    dialog = el('dialog', { id: 'embed-dialog', className: 'embed-dialog' });
    const title = el('h3', { textContent: 'Embed this view' });
    const hint = el('p', { textContent: 'Paste into a course page; the script tag once per page. Everything runs in the reader’s browser.' });
    const text = el('textarea', { id: 'embed-snippet', readOnly: true, rows: 5, spellcheck: false });
    const status = el('span', { id: 'embed-status', className: 'hint' });
    const copy = el('button', { type: 'button', id: 'embed-copy', textContent: 'Copy' });
    const close = el('button', { type: 'button', id: 'embed-close', textContent: 'Close' });
    copy.addEventListener('click', async () => {
      text.select();
      try {
        await navigator.clipboard.writeText(text.value);
        status.textContent = 'copied';
      } catch {
        status.textContent = document.execCommand('copy') ? 'copied' : 'select the text and copy it';
      }
    });
    close.addEventListener('click', () => dialog!.close());
    const row = el('div', { className: 'toolbar' });
    row.append(copy, close, status);
    dialog.append(title, hint, text, row);
    document.body.append(dialog);
  }
  return { dialog, text: dialog.querySelector('textarea')!, status: dialog.querySelector('#embed-status')! };
}

/** A toolbar button that shows `snippet()` (computed when clicked) in the dialog. */
export function embedButton(id: string, snippet: () => string): HTMLButtonElement {
  const b = el('button', { type: 'button', id, textContent: 'Embed', title: 'HTML snippet that shows this view in another page' });
  b.addEventListener('click', () => {
    const d = getDialog();
    d.text.value = snippet();
    d.status.textContent = '';
    d.dialog.showModal();
    d.text.select();
  });
  return b;
}

/** The library next to the app (dist/lib/decflow.js), as an absolute URL. */
export function libraryUrl(base: string = document.baseURI): string {
  return new URL('lib/decflow.js', base).href;
}
