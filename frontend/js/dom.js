// Small DOM and number-formatting helpers shared by the views.

/** Create an element: el("td", {class: "num", title: "…"}, "text", childNode, …). */
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === null || value === false) continue;
    if (key === "class") node.className = value;
    else if (key === "dataset") Object.assign(node.dataset, value);
    else if (key.startsWith("on")) node.addEventListener(key.slice(2), value);
    else node.setAttribute(key, value === true ? "" : value);
  }
  for (const child of children.flat()) {
    if (child === undefined || child === null || child === false) continue;
    node.append(child instanceof Node ? child : String(child));
  }
  return node;
}

/** Replace the children of `node`. */
export function fill(node, ...children) {
  node.replaceChildren();
  for (const child of children.flat()) if (child) node.append(child);
  return node;
}

export const $ = (id) => document.getElementById(id);

/** A number with `digits` decimals, or an en dash when missing. */
export function fmt(value, digits = 1) {
  if (value === null || value === undefined || Number.isNaN(value)) return "–";
  return Number(value).toFixed(digits);
}

/** A signed percentage change ("+12 %", "−3 %"). */
export function fmtChange(value, digits = 0) {
  if (value === null || value === undefined || Number.isNaN(value)) return "–";
  const text = Math.abs(value).toFixed(digits);
  if (Number(text) === 0) return `0 %`;
  return `${value > 0 ? "+" : "−"}${text} %`;
}

/** A table from a header row and body rows of cells (strings or nodes); numeric columns right-aligned. */
export function table(caption, header, rows, numericFrom = 1) {
  const cls = (i) => (i >= numericFrom ? "num" : undefined);
  return el("table", { class: "data" },
    caption ? el("caption", {}, caption) : null,
    el("thead", {}, el("tr", {}, header.map((h, i) => el("th", { scope: "col", class: cls(i) }, h)))),
    el("tbody", {}, rows.map((row) => el("tr", {}, row.map((cell, i) =>
      i === 0 ? el("th", { scope: "row" }, cell) : el("td", { class: cls(i) }, cell))))));
}

export function capitalise(text) {
  return text ? text[0].toUpperCase() + text.slice(1) : text;
}
