// Local file input: a file picker button and drag-and-drop onto an element. Files are read in the
// browser (File.arrayBuffer); nothing is uploaded anywhere.

export interface FileDropOptions {
  accept: string;
  label: string;
  onFile(name: string, bytes: Uint8Array): void;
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
    opts.onFile(file.name, new Uint8Array(await file.arrayBuffer()));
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
