// The page's shared state and a tiny event bus: panels publish what they learned (device opened,
// speeds measured, a recording finished, a processing run done) and others react.

const bus = new EventTarget();

export const state = {
  device: null,        // the device status object from the API once opened
  measured: {},        // { temperature_c, mirror_speed_deg_min, scanner_speed_deg_s, max_range_m }
  params: {},          // the acquisition parameters as the form holds them
  plan: null,          // the planner's answer for `params`
  planValid: false,    // whether the planner accepted `params`
  validateParams: null,  // re-plans now (set by the parameters panel)
  sampling: false,     // an acquisition is running
  recording: null,     // name of the latest recording in the data directory
  result: null,        // the latest processing run (report + ids of its outputs)
};

export function emit(name, detail) {
  bus.dispatchEvent(new CustomEvent(name, { detail }));
}

export function on(name, handler) {
  bus.addEventListener(name, (event) => handler(event.detail));
}

/** A one-line status message in the header (errors in red). */
export function say(text, isError = false) {
  const line = document.getElementById('status-line');
  if (!line) return;
  line.textContent = text;
  line.classList.toggle('error', isError);
}
