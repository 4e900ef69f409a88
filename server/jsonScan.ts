/**
 * A streaming JSON checker: text goes in as chunks, any size, and the only state kept is a
 * stack of open containers plus the first {@link KEPT_CHARS} characters of the string or
 * number being read. It checks the whole grammar (RFC 8259) and reports each scalar with
 * its path (`["buffers", 0, "uri"]`), so a 256 MiB glTF with a `data:` buffer is checked in
 * constant memory instead of being parsed into one string and one object tree
 * (sceneCheck.ts uses it).
 */

export type JsonPath = readonly (string | number)[];

/** A scalar: the string (its first KEPT_CHARS characters), or the literal/number text. */
export interface JsonScalar {
  kind: 'string' | 'number' | 'literal';
  text: string;
  /** True when the string was longer than what was kept. */
  cut: boolean;
}

/** Characters of a string kept for the caller (glTF needs `asset.version` and the start of a URI). */
export const KEPT_CHARS = 256;
/** Deeper nesting is refused: each open container costs a stack frame. */
export const MAX_DEPTH = 512;
/** Longer numbers or literals are refused (no real document has them; they would be kept whole). */
const MAX_TOKEN_CHARS = 512;

const NUMBER = /^-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?$/;
const CONTROL = /[\u0000-\u001f]/;
const ESCAPES: Readonly<Record<string, string>> = { '"': '"', '\\': '\\', '/': '/', b: '\b', f: '\f', n: '\n', r: '\r', t: '\t' };
const WHITESPACE = ' \t\n\r';

interface Frame {
  kind: 'object' | 'array';
  /** The member's key (objects) or the element's index (arrays). */
  at: string | number;
}

type Mode = 'value' | 'value-or-end' | 'key' | 'key-or-end' | 'colon' | 'after' | 'string' | 'escape' | 'unicode' | 'token' | 'done';

function indexOrInfinity(text: string, char: string, from: number): number {
  const at = text.indexOf(char, from);
  return at === -1 ? Infinity : at;
}

export class JsonSyntaxError extends Error {}

export class JsonScanner {
  private mode: Mode = 'value';
  private readonly stack: Frame[] = [];
  private text = '';
  private cut = false;
  private isKey = false;
  private unicode = '';
  private position = 0;
  /** The positions of the next quote and backslash in the chunk being read (Infinity: none). */
  private nextQuote = -1;
  private nextBackslash = -1;

  /** `onScalar` sees every string, number and literal value (not keys); `onOpen` every container at its path. */
  constructor(
    private readonly onScalar: (path: JsonPath, value: JsonScalar) => void,
    private readonly onOpen: (path: JsonPath, kind: 'object' | 'array') => void = () => undefined,
  ) {}

  /** Feeds the next piece of text. Throws a JsonSyntaxError at the first error. */
  push(chunk: string): void {
    // Each piece is a new chunk, even one equal to the last (comparing the strings would keep
    // the previous piece's quote and backslash positions for it).
    this.nextQuote = this.nextBackslash = -1;
    let i = 0;
    while (i < chunk.length) {
      if (this.mode === 'string') {
        i = this.readString(chunk, i);
        continue;
      }
      const c = chunk[i]!;
      this.step(c);
      i++;
      this.position++;
    }
  }

  /** Ends the text; throws when it is incomplete. */
  end(): void {
    if (this.mode === 'token') this.finishToken();
    if (this.mode !== 'done') this.fail('unexpected end of the JSON text');
  }

  private readString(chunk: string, from: number): number {
    // The next quote and backslash of this chunk, found once each (native, memchr-fast) and
    // reused until passed, so a long string costs two searches and one control-character test.
    if (this.nextQuote < from && this.nextQuote !== Infinity) this.nextQuote = indexOrInfinity(chunk, '"', from);
    if (this.nextBackslash < from && this.nextBackslash !== Infinity) this.nextBackslash = indexOrInfinity(chunk, '\\', from);
    const stop = Math.min(this.nextQuote, this.nextBackslash, chunk.length);
    const run = chunk.slice(from, stop);
    const control = CONTROL.exec(run);
    if (control) {
      this.position += control.index;
      this.fail('a control character inside a string');
    }
    this.keep(run.length > KEPT_CHARS ? run.slice(0, KEPT_CHARS + 1) : run);
    this.position += stop - from;
    if (stop === chunk.length) return stop;
    this.position++;
    if (chunk[stop] === '"') this.finishString();
    else this.mode = 'escape';
    return stop + 1;
  }

  private keep(piece: string): void {
    if (this.text.length >= KEPT_CHARS) {
      if (piece.length > 0) this.cut = true;
      return;
    }
    this.text += piece;
    if (this.text.length > KEPT_CHARS) {
      this.text = this.text.slice(0, KEPT_CHARS);
      this.cut = true;
    }
  }

  private step(c: string): void {
    switch (this.mode) {
      case 'escape':
        if (c === 'u') {
          this.mode = 'unicode';
          this.unicode = '';
        } else if (ESCAPES[c] !== undefined) {
          this.keep(ESCAPES[c]!);
          this.mode = 'string';
        } else this.fail(`an invalid escape "\\${c}"`);
        return;
      case 'unicode':
        if (!/[0-9a-fA-F]/.test(c)) this.fail('an invalid \\u escape');
        this.unicode += c;
        if (this.unicode.length === 4) {
          this.keep(String.fromCharCode(parseInt(this.unicode, 16)));
          this.mode = 'string';
        }
        return;
      case 'token':
        if (/[0-9a-zA-Z+\-.]/.test(c)) {
          if (this.text.length >= MAX_TOKEN_CHARS) this.fail('a number or literal too long');
          this.text += c;
          return;
        }
        this.finishToken();
        return this.step(c);
      default:
        break;
    }
    if (WHITESPACE.includes(c)) return;
    switch (this.mode) {
      case 'value':
      case 'value-or-end':
        if (this.mode === 'value-or-end' && c === ']') return this.close();
        return this.startValue(c);
      case 'key-or-end':
      case 'key':
        if (c === '}' && this.mode === 'key-or-end') return this.close();
        if (c !== '"') this.fail(`a "${c}" where a member name was expected`);
        return this.startString(true);
      case 'colon':
        if (c !== ':') this.fail(`a "${c}" where ":" was expected`);
        this.mode = 'value';
        return;
      case 'after': {
        const top = this.stack[this.stack.length - 1];
        if (!top) this.fail(`a "${c}" after the end of the JSON value`);
        if (c === ',') {
          if (top.kind === 'array') top.at = (top.at as number) + 1;
          this.mode = top.kind === 'array' ? 'value' : 'key';
          return;
        }
        if (c === (top.kind === 'array' ? ']' : '}')) return this.close();
        return this.fail(`a "${c}" where "," or "${top.kind === 'array' ? ']' : '}'}" was expected`);
      }
      case 'done':
        return this.fail(`a "${c}" after the end of the JSON value`);
      default:
        return this.fail(`an unexpected "${c}"`);
    }
  }

  private startValue(c: string): void {
    if (c === '{' || c === '[') {
      if (this.stack.length >= MAX_DEPTH) this.fail(`nesting deeper than ${MAX_DEPTH} levels`);
      const kind = c === '{' ? 'object' : 'array';
      this.onOpen(this.path(), kind);
      this.stack.push({ kind, at: kind === 'array' ? 0 : '' });
      this.mode = kind === 'array' ? 'value-or-end' : 'key-or-end';
      return;
    }
    if (c === '"') return this.startString(false);
    if (/[-0-9tfn]/.test(c)) {
      this.mode = 'token';
      this.text = c;
      return;
    }
    this.fail(`an unexpected "${c}" where a value was expected`);
  }

  private startString(isKey: boolean): void {
    this.isKey = isKey;
    this.text = '';
    this.cut = false;
    this.mode = 'string';
  }

  private finishString(): void {
    if (this.isKey) {
      // A member name only matters for the path: a cut one names nothing the caller asks for.
      this.stack[this.stack.length - 1]!.at = this.cut ? '\u0000' : this.text;
      this.mode = 'colon';
      return;
    }
    this.onScalar(this.path(), { kind: 'string', text: this.text, cut: this.cut });
    this.afterValue();
  }

  private finishToken(): void {
    const text = this.text;
    const kind = /^[-0-9]/.test(text) ? 'number' : 'literal';
    if (kind === 'number' ? !NUMBER.test(text) : !['true', 'false', 'null'].includes(text)) this.fail(`"${text.slice(0, 40)}" is not a JSON value`);
    this.onScalar(this.path(), { kind, text, cut: false });
    this.afterValue();
  }

  private close(): void {
    this.stack.pop();
    this.afterValue();
  }

  private afterValue(): void {
    this.text = '';
    this.mode = this.stack.length === 0 ? 'done' : 'after';
  }

  private path(): JsonPath {
    return this.stack.map((f) => f.at);
  }

  private fail(what: string): never {
    throw new JsonSyntaxError(`${what} at character ${this.position + 1}`);
  }
}
