/** A Storage in memory for the exercise tests, with switches to make it fail like real browsers do. */
export class FakeStorage implements Storage {
  data = new Map<string, string>();
  /** setItem throws QuotaExceededError, as a full localStorage does. */
  full = false;
  /** every call throws SecurityError, as a disabled localStorage does. */
  broken = false;
  get length() {
    return this.data.size;
  }
  clear() {
    this.data.clear();
  }
  key(i: number) {
    return [...this.data.keys()][i] ?? null;
  }
  getItem(k: string) {
    if (this.broken) throw new DOMException('denied', 'SecurityError');
    return this.data.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    if (this.broken) throw new DOMException('denied', 'SecurityError');
    if (this.full) throw new DOMException('full', 'QuotaExceededError');
    this.data.set(k, v);
  }
  removeItem(k: string) {
    if (this.broken) throw new DOMException('denied', 'SecurityError');
    this.data.delete(k);
  }
}
