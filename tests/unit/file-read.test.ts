// The Surfaces lab reads an opened file in chunks so the progress bar can show how much is read
// (web/widgets/file-drop.ts readFileWithProgress): the bytes must come out exactly, the fractions
// rise to 1, and a file that grows while it is read is refused instead of overrunning the buffer.
import { describe, expect, it } from 'vitest';
import { readFileWithProgress } from '../../web/widgets/file-drop';

/** A file whose stream yields `chunks` as they are (a real File's stream chunks as it likes). */
function chunkedFile(name: string, size: number, chunks: Uint8Array[]): File {
  const f = new File([new Uint8Array(size)], name);
  Object.defineProperty(f, 'stream', {
    value: () => new ReadableStream<Uint8Array>({ start(c) { chunks.forEach((x) => c.enqueue(x)); c.close(); } }),
  });
  return f;
}

describe('readFileWithProgress', () => {
  it('returns the bytes of a multi-megabyte file exactly, with fractions rising to 1', async () => {
    const bytes = new Uint8Array(3_000_001);
    for (let i = 0; i < bytes.length; i++) bytes[i] = (i * 2654435761) >>> 24;
    const seen: number[] = [];
    const out = await readFileWithProgress(new File([bytes], 'big.obj'), (f) => seen.push(f));
    expect(out.length).toBe(bytes.length);
    expect(Buffer.from(out).equals(Buffer.from(bytes))).toBe(true);
    expect(seen[0]).toBe(0);
    expect(seen[seen.length - 1]).toBe(1);
    for (let i = 1; i < seen.length; i++) expect(seen[i]).toBeGreaterThanOrEqual(seen[i - 1]);
  });

  it('reports each chunk as a fraction of the size', async () => {
    const seen: number[] = [];
    const f = chunkedFile('c.obj', 10, [new Uint8Array(4).fill(1), new Uint8Array(6).fill(2)]);
    const out = await readFileWithProgress(f, (x) => seen.push(x));
    expect(seen).toEqual([0, 0.4, 1]);
    expect(Array.from(out)).toEqual([1, 1, 1, 1, 2, 2, 2, 2, 2, 2]);
  });

  it('refuses a file that yields more bytes than its size, naming it', async () => {
    const f = chunkedFile('grew.obj', 4, [new Uint8Array(3), new Uint8Array(3)]);
    await expect(readFileWithProgress(f, () => {})).rejects.toThrow('grew.obj changed while it was read');
  });

  it('gives what was there when the file shrank, and an empty file at once', async () => {
    const out = await readFileWithProgress(chunkedFile('s.obj', 8, [new Uint8Array(5).fill(7)]), () => {});
    expect(Array.from(out)).toEqual([7, 7, 7, 7, 7]);
    const seen: number[] = [];
    expect((await readFileWithProgress(new File([], 'e.obj'), (x) => seen.push(x))).length).toBe(0);
    expect(seen).toEqual([0]);
  });
});
