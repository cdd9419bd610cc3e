// Cards whose table is wider than the card get data-overflow="true" (CSS then shows a hint to scroll).

const observer = new ResizeObserver((entries) => entries.forEach((e) => mark(e.target)));

function mark(card) {
  card.dataset.overflow = String(card.scrollWidth > card.clientWidth + 1);
}

/** Keep `cards` marked as their size or content changes. */
export function watchOverflow(cards) {
  for (const card of cards) {
    observer.observe(card);
    new MutationObserver(() => mark(card)).observe(card, { childList: true, subtree: true });
    mark(card);
  }
}
