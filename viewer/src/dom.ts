// Small DOM helpers shared by the viewer's modules: elements, buttons, downloads, numbers.

export function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...kids: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v);
  }
  e.append(...kids);
  return e;
}

export function button(label: string, tip: string, onClick: () => void, id?: string): HTMLButtonElement {
  const b = el('button', { title: tip, type: 'button', text: label });
  if (id) b.id = id;
  b.addEventListener('click', () => {
    onClick();
    // Keys belong to the shortcuts, not to the last button clicked (space would click it again).
    b.blur();
  });
  return b;
}

/** Offers `data` (text or bytes) as a download named `name`. */
export function download(name: string, data: string | Uint8Array<ArrayBuffer>, type: string): void {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

export const fmt = (v: number, d = 3) => (Number.isFinite(v) ? v.toFixed(d) : '–');

export function mean(a: number[]): number {
  return a.length ? a.reduce((x, y) => x + y, 0) / a.length : NaN;
}
