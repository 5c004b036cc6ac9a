/**
 * The toolbar's Copy link and QR code: the current URL (with its widget state and section)
 * to the clipboard, or as a QR code a student can scan from the projected slide.
 */
import { notify } from "./notice";

async function copyLink(): Promise<void> {
  const url = location.href;
  try {
    await navigator.clipboard.writeText(url);
    notify("Link copied to the clipboard.");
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
  const url = document.createElement("p");
  url.className = "qr-url";
  const close = document.createElement("button");
  close.type = "button";
  close.textContent = "Close";
  close.addEventListener("click", () => {
    dialog.close();
  });
  dialog.append(title, canvas, url, close);
  // A click on the backdrop (outside the dialog's box) closes it too.
  dialog.addEventListener("click", (e) => {
    if (e.target === dialog) dialog.close();
  });
  document.body.append(dialog);
  return dialog;
}

async function showQr(): Promise<void> {
  const dialog = qrDialog();
  const canvas = dialog.querySelector("canvas");
  const url = dialog.querySelector(".qr-url");
  if (!canvas || !url) return;
  const href = location.href;
  url.textContent = href;
  canvas.setAttribute("aria-label", `QR code of ${href}`);
  try {
    const QRCode = await import("qrcode");
    // Black on white whatever the theme: phone cameras read dark modules on light best.
    await QRCode.toCanvas(canvas, href, {
      width: 320,
      margin: 2,
      errorCorrectionLevel: "M",
      color: { dark: "#000000", light: "#ffffff" },
    });
  } catch {
    notify("The QR code could not be drawn; the link is shown instead.");
  }
  dialog.showModal();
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
