/**
 * The element factories every widget builds its view with: one call says what an element
 * is (its tag, class, text, attributes and children) where five statements of
 * createElement and setAttribute said it before.
 */

export type Child = Node | string;

export interface Props {
  readonly className?: string;
  readonly id?: string;
  readonly text?: string;
  /** Set with setAttribute: ARIA, role, data-*, and anything without a property. */
  readonly attrs?: Readonly<Record<string, string>>;
  readonly hidden?: boolean;
}

/** An HTML element of `tag` with `props`, holding `children` in order. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Props = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (props.className !== undefined) e.className = props.className;
  if (props.id !== undefined) e.id = props.id;
  if (props.text !== undefined) e.textContent = props.text;
  if (props.hidden === true) e.hidden = true;
  for (const [name, value] of Object.entries(props.attrs ?? {})) e.setAttribute(name, value);
  e.append(...children);
  return e;
}

/** A button that does `onClick`: type=button, so that inside a form it never submits it. */
export function button(text: string, className: string, onClick: () => void): HTMLButtonElement {
  const b = el("button", { className, text });
  b.type = "button";
  b.addEventListener("click", onClick);
  return b;
}

const SVG_NS = "http://www.w3.org/2000/svg";

/**
 * An SVG element with its attributes (a number is written as given: round it first where
 * the markup should stay short) and children.
 */
export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Readonly<Record<string, string | number>> = {},
  ...children: Child[]
): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attrs)) e.setAttribute(name, String(value));
  e.append(...children);
  return e;
}

/** Sets SVG attributes of an existing element: for the marks a redraw moves. */
export function setSvg(e: SVGElement, attrs: Readonly<Record<string, string | number>>): void {
  for (const [name, value] of Object.entries(attrs)) e.setAttribute(name, String(value));
}

/**
 * Calls `then` each time `target` changes size: a layout read there, once, spares a frame
 * from reading layout. Without ResizeObserver (an old browser, a test DOM) it never calls.
 */
export function onResize(target: Element, then: () => void): void {
  if (typeof ResizeObserver === "function")
    new ResizeObserver(() => {
      then();
    }).observe(target);
}
