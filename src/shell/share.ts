/**
 * The toolbar's Copy link and QR code: the current URL (with its widget state and section)
 * to the clipboard, or as a QR code a student can scan from the projected slide.
 */
import { notify } from "../core/notice";

async function copyLink(): Promise<void> {
  const url = location.href;
  try {
    await navigator.clipboard.writeText(url);
    notify("Link copied to the clipboard.", { transient: true });
  } catch {
    // No clipboard (an insecure origin, a refused permission, an old browser): show the
    // link itself, so it can still be copied by hand.
    notify(`Copying is not available here. The link is: ${url}`);
  }
}

function qrDialog(): HTMLDialogElement {
  const existing = document.getElementById("qr-dialog");
  if (existing instanceof HTMLDialogElement) return existing;
  const dialog = document.createElement("dialog");
  dialog.id = "qr-dialog";
  dialog.className = "qr-dialog";
  dialog.setAttribute("aria-labelledby", "qr-dialog-title");
  const title = document.createElement("h2");
  title.id = "qr-dialog-title";
  title.textContent = "This page as a QR code";
  const canvas = document.createElement("canvas");
  canvas.className = "qr-canvas";
  canvas.setAttribute("role", "img");
  const error = document.createElement("p");
  error.className = "qr-error";
  error.setAttribute("role", "alert");
  error.hidden = true;
  // A long link is a long unbroken word: it wraps anywhere and scrolls in a box of its own,
  // so that the title and the Close button stay on screen.
  const url = document.createElement("p");
  url.className = "qr-url";
  url.tabIndex = 0;
  url.setAttribute("role", "group");
  url.setAttribute("aria-label", "The link");
  const close = document.createElement("button");
  close.type = "button";
  close.textContent = "Close";
  // showModal focuses the first focusable element: Close, not the scrollable link text.
  close.autofocus = true;
  close.addEventListener("click", () => {
    dialog.close();
  });
  dialog.append(title, canvas, error, url, close);
  // A click on the backdrop (outside the dialog's box) closes it too.
  dialog.addEventListener("click", (e) => {
    if (e.target === dialog) dialog.close();
  });
  document.body.append(dialog);
  return dialog;
}

/** Opens the dialog with the current URL as a QR code (the toolbar button, and Q while presenting). */
export async function showQr(): Promise<void> {
  const dialog = qrDialog();
  const canvas = dialog.querySelector("canvas");
  const url = dialog.querySelector(".qr-url");
  const error = dialog.querySelector<HTMLElement>(".qr-error");
  if (!canvas || !url || !error) return;
  const href = location.href;
  url.textContent = href;
  canvas.setAttribute("aria-label", "QR code of the link below");
  error.hidden = true;
  canvas.hidden = false;
  try {
    const QRCode = await import("qrcode");
    // Black on white whatever the theme: phone cameras read dark modules on light best.
    // Level L holds the most characters: a long link still fits before it gives up.
    const level = href.length > 1000 ? "L" : "M";
    await QRCode.toCanvas(canvas, href, {
      width: 320,
      margin: 2,
      errorCorrectionLevel: level,
      color: { dark: "#000000", light: "#ffffff" },
    });
  } catch {
    // Inside the dialog: a notice on the page would sit behind its backdrop, out of reach.
    canvas.hidden = true;
    const why = href.length > 1500 ? `: the link is too long for one (${href.length} characters)` : "";
    error.textContent = `The QR code could not be drawn${why}. The link is below: copy it instead.`;
    error.hidden = false;
  }
  if (!dialog.open) dialog.showModal();
}

function button(text: string, className: string, onClick: () => Promise<void>): HTMLButtonElement {
  const b = document.createElement("button");
  b.type = "button";
  b.className = className;
  b.textContent = text;
  b.addEventListener("click", () => {
    void onClick();
  });
  return b;
}

export function setupShare(toolbar: HTMLElement): void {
  toolbar.append(button("Copy link", "toolbar-copy", copyLink), button("QR code", "toolbar-qr", showQr));
}
