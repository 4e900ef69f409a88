/**
 * Turning anything thrown into a message a user can read: one line, no stack
 * trace. Every layer uses this one helper (the editor, the share links, the CLI).
 */

/** The message of `error` (an Error's message, a thrown string), never a stack trace. */
export function errorMessage(error: unknown): string {
  if (error instanceof Error) return error.message || error.name;
  if (typeof error === 'string') return error;
  return 'Unknown error.';
}

/** The message with a final full stop, so it can be followed by another sentence. */
export function asSentence(message: string): string {
  const trimmed = message.trim();
  return /[.!?…]$/.test(trimmed) ? trimmed : `${trimmed}.`;
}
