// Cards whose table is wider than the card get data-overflow="true" (CSS then shows a hint to scroll).

const observer = new ResizeObserver((entries) => entries.forEach((e) => mark(e.target)));
const changed = new Set(); // cards whose content changed since the last frame

function mark(card) {
  const overflow = String(card.scrollWidth > card.clientWidth + 1);
  if (card.dataset.overflow !== overflow) card.dataset.overflow = overflow;
}

/** Mark the changed cards once, with the next frame: reading a card's width lays the page out, and a redraw
 * changes the cards many times in a row (each plot of a card, each table). */
function markChanged(card) {
  if (!changed.size) {
    requestAnimationFrame(() => {
      changed.forEach(mark);
      changed.clear();
    });
  }
  changed.add(card);
}

/** Keep `cards` marked as their size or content changes. */
export function watchOverflow(cards) {
  for (const card of cards) {
    observer.observe(card);
    new MutationObserver(() => markChanged(card)).observe(card, { childList: true, subtree: true });
    mark(card);
  }
}
