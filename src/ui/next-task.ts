/**
 * Resolves in a new task of the event loop (a microtask would run in the current one): work after
 * `await nextTask()` is a separate task, so the browser can paint and handle input in between, and
 * neither part counts as one long task.
 */
export function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}
