// Local file input: a file picker button and drag-and-drop onto an element. Files are read in the
// browser (File.arrayBuffer); nothing is uploaded anywhere.

export interface FileDropOptions {
  accept: string;
  label: string;
  onFile(name: string, bytes: Uint8Array): void;
  /** Take the chosen file instead of having it read here (the caller reads it, e.g. with
   *  `readFileWithProgress`); `onFile` is then not called. */
  onPick?(file: File): void;
  /** Refuse larger files before reading them (memory stays bounded). */
  maxBytes?: number;
  onError?(message: string): void;
}

/** Make `target` a drop zone and return a picker button to put in a toolbar. */
export function attachFileDrop(target: HTMLElement, opts: FileDropOptions): HTMLElement {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = opts.accept;
  input.hidden = true;
  input.dataset.role = 'file-input';
  const button = document.createElement('button');
  button.type = 'button';
  button.textContent = opts.label;
  button.addEventListener('click', () => input.click());
  const read = async (file: File | undefined) => {
    if (!file) return;
    if (opts.maxBytes !== undefined && file.size > opts.maxBytes) {
      opts.onError?.(`${file.name}: the file is ${Math.round(file.size / 2 ** 20)} MB; the limit is ${Math.round(opts.maxBytes / 2 ** 20)} MB`);
      return;
    }
    if (opts.onPick) opts.onPick(file);
    else opts.onFile(file.name, new Uint8Array(await file.arrayBuffer()));
  };
  input.addEventListener('change', () => {
    void read(input.files?.[0]);
    input.value = '';
  });
  target.addEventListener('dragover', (e) => {
    e.preventDefault();
    target.classList.add('dragging');
  });
  target.addEventListener('dragleave', () => target.classList.remove('dragging'));
  target.addEventListener('drop', (e) => {
    e.preventDefault();
    target.classList.remove('dragging');
    void read(e.dataTransfer?.files?.[0]);
  });
  const wrap = document.createElement('span');
  wrap.append(button, input);
  return wrap;
}

/** The bytes of `file`, read in chunks with `onFraction(read / size)` after each (0 to 1), into
 *  one buffer of the file's size (no copy at the end). */
export async function readFileWithProgress(file: File, onFraction: (f: number) => void): Promise<Uint8Array> {
  const out = new Uint8Array(file.size);
  const reader = file.stream().getReader();
  let at = 0;
  onFraction(0);
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    if (at + value.length > out.length) throw new Error(`${file.name} changed while it was read`);
    out.set(value, at);
    at += value.length;
    onFraction(out.length ? at / out.length : 1);
  }
  return at === out.length ? out : out.subarray(0, at);
}
