// Colour-blind-safe palette (Okabe & Ito 2008) and the fixed styles of each kind of trace.
// Every series also differs in line style or width, so the plots read in greyscale too.

export const OKABE_ITO = {
  black: "#000000",
  orange: "#E69F00",
  skyBlue: "#56B4E9",
  green: "#009E73",
  yellow: "#F0E442",
  blue: "#0072B2",
  vermillion: "#D55E00",
  purple: "#CC79A7",
};

export const STYLE = {
  band: { fill: "rgba(120, 120, 120, 0.25)" },
  referenceMean: { color: "#555555", width: 1.5, dash: "solid" },
  normal: { color: OKABE_ITO.blue, width: 2.5, dash: "dash" },
  pathological: { color: OKABE_ITO.vermillion, width: 3, dash: "solid" },
  otherLeg: { color: OKABE_ITO.purple, width: 2, dash: "dot" },
  humanToeOff: { color: "#555555", width: 1.5, dash: "dot" },
};

/** Physical legs in the stick figure: colours no plot uses for a series (blue is the normal gait,
 * vermillion/orange the simulated one). */
export const LEG_COLOUR = { right: OKABE_ITO.green, left: OKABE_ITO.black };

/** Diverging scale for deviations (blue below the reference, vermillion above), white at zero. */
export const DIVERGING = [
  [0, OKABE_ITO.blue],
  [0.5, "#FFFFFF"],
  [1, OKABE_ITO.vermillion],
];

/** Plot font size in px; larger on a projector. */
export function plotFontSize() {
  return document.documentElement.classList.contains("projector") ? 17 : 12;
}

/** Height (px) of one row of phase labels above a cycle plot (font plotFontSize() − 2, with line spacing). */
export function phaseRowPx() {
  return Math.ceil(1.4 * (plotFontSize() - 2));
}
