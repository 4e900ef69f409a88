import { describe, expect, it } from 'vitest';
import { actionForKey, shortcutLabels, type Action } from './actions';

const action = (id: Action['id'], keys: Action['keys']): Action => ({ id, group: 'Edit', label: () => id, keys, enabled: () => true, perform: () => undefined });
const key = (k: string, mods: { ctrlKey?: boolean; shiftKey?: boolean; metaKey?: boolean } = {}) =>
  ({ key: k, ctrlKey: false, shiftKey: false, metaKey: false, ...mods }) as KeyboardEvent;

describe('actionForKey', () => {
  const actions = [
    action('undo', [{ key: 'z', ctrl: true }]),
    action('redo', [{ key: 'z', ctrl: true, shift: true }, { key: 'y', ctrl: true }]),
    action('add-keyframe', [{ key: 'k' }]),
    action('previous-keyframe', [{ key: 'ArrowLeft' }]),
    action('previous-frame', [{ key: 'ArrowLeft', shift: true }]),
    action('help', [{ key: '?' }]),
  ];

  it('tells Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y apart (⌘ counts as Ctrl)', () => {
    expect(actionForKey(actions, key('z', { ctrlKey: true }))?.id).toBe('undo');
    expect(actionForKey(actions, key('Z', { ctrlKey: true, shiftKey: true }))?.id).toBe('redo');
    expect(actionForKey(actions, key('y', { metaKey: true }))?.id).toBe('redo');
  });

  it('matches letters case-insensitively but requires the modifiers exactly', () => {
    expect(actionForKey(actions, key('K'))?.id).toBe('add-keyframe');
    expect(actionForKey(actions, key('k', { ctrlKey: true }))).toBeUndefined();
  });

  it('separates arrow keys with and without Shift, and matches "?" whatever Shift does', () => {
    expect(actionForKey(actions, key('ArrowLeft'))?.id).toBe('previous-keyframe');
    expect(actionForKey(actions, key('ArrowLeft', { shiftKey: true }))?.id).toBe('previous-frame');
    expect(actionForKey(actions, key('?', { shiftKey: true }))?.id).toBe('help');
  });
});

describe('shortcutLabels', () => {
  it('lists every binding of an action as the help overlay shows it', () => {
    expect(shortcutLabels(action('redo', [{ key: 'z', ctrl: true, shift: true }, { key: 'y', ctrl: true }]))).toEqual(['Ctrl+Shift+Z', 'Ctrl+Y']);
    expect(shortcutLabels(action('previous-frame', [{ key: 'ArrowLeft', shift: true }, { key: ',' }]))).toEqual(['Shift+←', ',']);
    expect(shortcutLabels(action('delete-keyframe', [{ key: 'Delete' }, { key: 'Backspace' }]))).toEqual(['Delete', 'Backspace']);
    expect(shortcutLabels(action('play-pause', [{ key: ' ' }]))).toEqual(['Space']);
  });

  it('shows "?" once, whichever Shift its bindings take', () => {
    expect(shortcutLabels(action('help', [{ key: '?', shift: true }, { key: '?' }]))).toEqual(['?']);
  });
});
