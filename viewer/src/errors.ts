// The error bar: the core's messages (and the viewer's own), wrapped, several at a time. A
// successful action clears the bar, except inside a batch (restoring a shared link runs many
// actions: every refusal among them stays listed). Every message is also kept in `all` for the
// test hook.

/** Messages shown at once (newest first; the oldest beyond this are dropped). */
export const MAX_SHOWN = 6;

/** The list of messages to show after adding `msg` to `shown` ('' clears). Pure. */
export function nextShown(shown: string[], msg: string, batch: boolean): string[] {
  if (msg === '') return batch ? shown : [];
  return [msg, ...shown.filter((m) => m !== msg)].slice(0, MAX_SHOWN);
}

export class ErrorBar {
  readonly el: HTMLElement;
  readonly all: string[] = [];
  private shown: string[] = [];
  private depth = 0;

  constructor(el: HTMLElement) {
    this.el = el;
  }

  showError(msg: string): void {
    if (msg) this.all.push(msg);
    this.shown = nextShown(this.shown, msg, this.depth > 0);
    this.render();
  }

  /** Runs f with clearing suspended, so that every refusal in it stays shown. */
  batch(f: () => void): void {
    if (this.depth === 0) this.shown = [];
    this.depth++;
    try {
      f();
    } finally {
      this.depth--;
      this.render();
    }
  }

  private render(): void {
    this.el.replaceChildren();
    this.el.hidden = this.shown.length === 0;
    if (this.el.hidden) return;
    for (const m of this.shown) {
      const p = document.createElement('p');
      p.textContent = m;
      this.el.append(p);
    }
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'close';
    close.title = 'Dismiss these messages';
    close.setAttribute('aria-label', 'Dismiss');
    close.textContent = '×';
    close.addEventListener('click', () => {
      this.shown = [];
      this.render();
    });
    this.el.append(close);
  }

  /** The text shown (messages joined by newlines). */
  get text(): string {
    return this.shown.join('\n');
  }
}
