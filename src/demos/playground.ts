// Placeholder: the real demo replaces this file.
import type { MountDemo } from './types';

export const mount: MountDemo = (host) => {
  const note = document.createElement('p');
  note.textContent = 'This demo is being built.';
  host.append(note);
  return { dispose: () => note.remove() };
};
