// The REST API (same origin): JSON in and out, errors turned into words.

const BUSY_RETRIES = 3;

export class ApiError extends Error {
  constructor(status, message, field = null, id = null) {
    super(message);
    this.status = status;
    this.field = field;
    this.id = id; // of a 500: the id under which the server logged the error
  }
}

/** The offending field and a sentence from an error body.
 * The API answers {ok: false, status, error, message, errors: [{field, message}]}; FastAPI's own
 * {detail: …} is understood too. */
export function describeError(status, body) {
  if (body && Array.isArray(body.errors) && body.errors.length) {
    const first = body.errors[0];
    return { field: first.field || null, message: body.message || `${first.field}: ${first.message}` };
  }
  if (body && typeof body.message === "string") return { field: null, message: body.message };
  const detail = body?.detail;
  if (Array.isArray(detail) && detail.length) {
    const loc = (detail[0].loc || []).filter((p) => p !== "body" && p !== "query");
    const field = loc.length ? loc.join(".") : null;
    return { field, message: field ? `${field}: ${detail[0].msg}` : String(detail[0].msg) };
  }
  if (typeof detail === "string") return { field: null, message: detail };
  if (status === 503) return { field: null, message: "the server is busy with other simulations; try again" };
  return { field: null, message: `the server answered HTTP ${status}` };
}

const sleep = (ms, signal) => new Promise((resolve, reject) => {
  const timer = setTimeout(resolve, ms);
  signal?.addEventListener("abort", () => { clearTimeout(timer); reject(signal.reason); }, { once: true });
});

/** fetch with 503 retries (honouring Retry-After) and errors as ApiError. */
async function request(path, { method = "GET", body, signal, accept = "application/json" } = {}) {
  for (let attempt = 0; ; attempt += 1) {
    let response;
    try {
      response = await fetch(path, {
        method, signal,
        headers: body === undefined ? { Accept: accept } : { Accept: accept, "Content-Type": "application/json" },
        body: body === undefined ? undefined : JSON.stringify(body),
      });
    } catch (error) {
      if (error.name === "AbortError") throw error;
      throw new ApiError(0, "cannot reach the pathogait server (is `pathogait serve` running?)");
    }
    if (response.status === 503 && attempt < BUSY_RETRIES) {
      const wait = Number(response.headers.get("Retry-After")) || 1;
      await sleep(Math.min(wait, 10) * 1000, signal);
      continue;
    }
    if (!response.ok) {
      const errorBody = await response.json().catch(() => null);
      const { field, message } = describeError(response.status, errorBody);
      throw new ApiError(response.status, message, field, errorBody?.id ?? null);
    }
    return response;
  }
}

export async function getJSON(path, signal) {
  return (await request(path, { signal })).json();
}

export async function postJSON(path, body, signal) {
  return (await request(path, { method: "POST", body, signal })).json();
}

export async function deleteJSON(path, signal) {
  return (await request(path, { method: "DELETE", signal })).json();
}

/** The simulation's gait cycle as CSV text. */
export async function postCSV(path, body, signal) {
  return (await request(path, { method: "POST", body, signal, accept: "text/csv" })).text();
}

export const api = {
  health: (signal) => getJSON("/api/health", signal),
  meta: (signal) => getJSON("/api/meta", signal),
  presets: (signal) => getJSON("/api/presets", signal),
  references: (signal) => getJSON("/api/references", signal),
  // the page's answer: lean (no reference_curves: reference.js has them; floats to 6 significant digits)
  simulate: (body, signal) => postJSON("/api/simulate", body, signal),
  simulateFull: (body, signal) => postJSON("/api/simulate?detail=full", body, signal),
  simulateCSV: (body, signal) => postCSV("/api/simulate?format=csv", body, signal),
  sweep: (body, signal) => postJSON("/api/sweep", body, signal),
  atlasAxes: (preset, signal) => getJSON(`/api/atlas/axes?preset=${encodeURIComponent(preset)}`, signal),
  atlas: (body, signal) => postJSON("/api/atlas", body, signal),
  atlasProgress: (id, since, signal) => getJSON(`/api/atlas/${encodeURIComponent(id)}?since=${since}`, signal),
  atlasCancel: (id, signal) => deleteJSON(`/api/atlas/${encodeURIComponent(id)}`, signal),
};
