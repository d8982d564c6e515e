// The JSON API client (docs/api.md): every request goes through here so the token, error messages
// and binary geometry are handled once. A token given as ?token=… in the page URL is sent along.

const token = new URLSearchParams(window.location.search).get('token');

function withToken(path) {
  if (!token) return path;
  return path + (path.includes('?') ? '&' : '?') + 'token=' + encodeURIComponent(token);
}

function headers(extra = {}) {
  return token ? { ...extra, Authorization: `Bearer ${token}` } : extra;
}

export class ApiError extends Error {
  constructor(status, message, body) {
    super(message);
    this.status = status;
    this.body = body;
    this.where = body?.error?.where || '';
    // The parameter a message names ("parameter 'stepsize' (--stepsize) is 0, …"), when `where`
    // is only the request part ("params", "triangulate").
    this.key = /parameter '([A-Za-z0-9_]+)'/.exec(message)?.[1] || '';
  }
}

/** The server's message without the "WHERE: " it already starts with (shown beside WHERE). */
export function bareMessage(message, where) {
  let text = message;
  while (where && text.startsWith(`${where}: `)) text = text.slice(where.length + 2);
  return text;
}

async function check(response) {
  if (response.ok) return response;
  let body = null;
  let message = `${response.status} ${response.statusText}`;
  try {
    body = await response.json();
    message = body.error?.message || body.message || (typeof body.error === 'string' ? body.error : message);
  } catch { /* not JSON */ }
  throw new ApiError(response.status, bareMessage(message, body?.error?.where), body);
}

export async function getJson(path) {
  const response = await check(await fetch(withToken(path), { headers: headers() }));
  return response.json();
}

export async function postJson(path, body = {}) {
  const response = await check(await fetch(withToken(path), {
    method: 'POST', headers: headers({ 'Content-Type': 'application/json' }), body: JSON.stringify(body),
  }));
  const text = await response.text();
  return text ? JSON.parse(text) : {};
}

export async function deleteJson(path) {
  const response = await check(await fetch(withToken(path), { method: 'DELETE', headers: headers() }));
  return response.json();
}

/** A raw upload (a file into the data directory): the body as it is, not JSON. */
export async function postBytes(path, bytes) {
  const response = await check(await fetch(withToken(path), {
    method: 'POST', headers: headers({ 'Content-Type': 'application/octet-stream' }), body: bytes,
  }));
  return response.json();
}

export async function getBinary(path) {
  const response = await check(await fetch(withToken(path), { headers: headers() }));
  return response.arrayBuffer();
}

let tables = null;
/** GET /api/params, asked once per page: every panel builds its form from it. */
export function paramTables() {
  tables ??= getJson('/api/params').catch((e) => { tables = null; throw e; });
  return tables;
}

/** A URL for links (downloads) and EventSource, which cannot send headers. */
export function url(path) {
  return withToken(path);
}

/** Server-Sent Events: calls onEvent(name, data) per event; returns the EventSource. */
export function subscribe(path, names, onEvent, onError) {
  const source = new EventSource(withToken(path));
  for (const name of names) {
    source.addEventListener(name, (event) => onEvent(name, event.data ? JSON.parse(event.data) : null));
  }
  if (onError) source.onerror = onError;
  return source;
}
