// Compact, URL-safe encoding of a closed curve's points for shared links: coordinates quantised to
// a grid of 1/QUANTUM, first point absolute, then deltas, zigzag varints, base64url. Pure.

export const QUANTUM = 2048;
const VERSION = '1';

function zigzag(v: number): number {
  return v >= 0 ? 2 * v : -2 * v - 1;
}
function unzigzag(u: number): number {
  return u % 2 === 0 ? u / 2 : -(u + 1) / 2;
}

function pushVarint(out: number[], u: number): void {
  while (u >= 128) {
    out.push((u % 128) | 128);
    u = Math.floor(u / 128);
  }
  out.push(u);
}

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

function toBase64Url(bytes: number[]): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const [a, b = 0, c = 0] = [bytes[i], bytes[i + 1], bytes[i + 2]];
    const n = (a << 16) | (b << 8) | c;
    const chars = i + 1 >= bytes.length ? 2 : i + 2 >= bytes.length ? 3 : 4;
    for (let k = 0; k < chars; k++) s += B64[(n >> (18 - 6 * k)) & 63];
  }
  return s;
}

function fromBase64Url(s: string): number[] {
  const bytes: number[] = [];
  let acc = 0, bits = 0;
  for (const ch of s) {
    const v = B64.indexOf(ch);
    if (v < 0) throw new Error(`the curve code contains '${ch}', which is not a base64url character`);
    acc = ((acc << 6) | v) & 0xffffff;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push((acc >> bits) & 255);
    }
  }
  return bytes;
}

/** Round coordinates to the grid the encoding uses (so encode(decode(x)) is exact). */
export function quantize(xy: ArrayLike<number>): Float64Array {
  const out = new Float64Array(xy.length);
  for (let i = 0; i < xy.length; i++) out[i] = Math.round(xy[i] * QUANTUM) / QUANTUM + 0; // + 0: no -0
  return out;
}

/** Encode interleaved x, y coordinates (rounded to 1/QUANTUM). */
export function encodePoints(xy: ArrayLike<number>): string {
  if (xy.length % 2 !== 0) throw new Error('points must be x, y pairs');
  const bytes: number[] = [];
  pushVarint(bytes, xy.length / 2);
  let px = 0, py = 0;
  for (let i = 0; i < xy.length; i += 2) {
    const x = Math.round(xy[i] * QUANTUM), y = Math.round(xy[i + 1] * QUANTUM);
    if (!Number.isFinite(x) || !Number.isFinite(y)) throw new Error(`point ${i / 2} is not finite`);
    pushVarint(bytes, zigzag(x - px));
    pushVarint(bytes, zigzag(y - py));
    px = x;
    py = y;
  }
  return VERSION + toBase64Url(bytes);
}

/** Decode a string made by encodePoints; throws a readable Error on malformed input. */
export function decodePoints(code: string): Float64Array {
  if (!code.startsWith(VERSION)) throw new Error('the curve code in the link is not in a format this version understands');
  const bytes = fromBase64Url(code.slice(VERSION.length));
  let pos = 0;
  const next = (): number => {
    let u = 0, mul = 1;
    for (;;) {
      if (pos >= bytes.length) throw new Error('the curve code in the link is truncated');
      const b = bytes[pos++];
      u += (b & 127) * mul;
      if (b < 128) return u;
      mul *= 128;
      if (mul > 2 ** 42) throw new Error('the curve code in the link is corrupt');
    }
  };
  const count = next();
  if (count > 100_000) throw new Error('the curve code in the link has too many points');
  const out = new Float64Array(2 * count);
  let x = 0, y = 0;
  for (let i = 0; i < count; i++) {
    x += unzigzag(next());
    y += unzigzag(next());
    out[2 * i] = x / QUANTUM;
    out[2 * i + 1] = y / QUANTUM;
  }
  return out;
}
