/**
 * Core failures as a typed error: the message, and the keyframes it names so
 * an editor can say the same with its own labels.
 */
import * as wasm from './pkg/optflowcam_core.js';
import { errorMessage } from '../model/errors';

/**
 * A failure reported by the core (bad input, or a path that leaves the range
 * of numbers); the module stays usable. `message` numbers keyframes from 1;
 * `keyframes` are the ones it names (0-based, time order), so an editor can
 * say the same with its own labels: `error.labelled((i) => label)`.
 */
export class CoreError extends Error {
  override name = 'CoreError';

  constructor(
    message: string,
    /** The keyframes the message names, 0-based indices in time order. */
    readonly keyframes: readonly number[] = [],
    /** The core's sentence with `{0}`, `{1}`, … where those keyframes go, after the `what` prefix. */
    private readonly template: string = message,
    private readonly prefix = '',
  ) {
    super(message);
  }

  /** The message with keyframe `keyframes[j]` written as `label(keyframes[j])`. */
  labelled(label: (index: number) => string): string {
    return this.prefix + fillTemplate(this.template, this.keyframes, label);
  }
}

function fillTemplate(template: string, keys: readonly number[], label: (index: number) => string): string {
  return template.replace(/\{(\d+)\}/g, (whole, j: string) => {
    const key = keys[Number(j)];
    return key === undefined ? whole : label(key);
  });
}

/** Runs a core call; the core's Failure (or any thrown error) becomes a CoreError whose message starts with `what`. */
export function call<T>(what: string, f: () => T): T {
  try {
    return f();
  } catch (e) {
    throw toCoreError(what, e);
  }
}

function toCoreError(what: string, e: unknown): CoreError {
  const prefix = `${what}: `;
  if (e instanceof wasm.Failure) {
    const [template, keyframes] = [e.template, Array.from(e.keys)];
    e.free();
    return new CoreError(prefix + fillTemplate(template, keyframes, (i) => String(i + 1)), keyframes, template, prefix);
  }
  return new CoreError(prefix + errorMessage(e));
}
