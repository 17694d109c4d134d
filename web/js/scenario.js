// The form <-> the scenario JSON <-> the URL.
//
// Each control names its scenario field in `data-path` (`median.slope`), the same path the
// core's errors name, so an error lands beside its field. `data-kind` says how to read it:
// `plain` (a number as typed), `length` (m, or ft in US units), `speed` (km/h, or mph), `name`
// (a select's value), `bool` (a checkbox). A blank box means the core's default and is left out
// of the scenario. The URL holds the fields given, in SI, plus `units`. The defaults shown (the
// placeholders, `data-default`, the radio checked first) are the core's (`defaults()`).
//
// The driver's fields exist only for their choice: a control inside an element with
// `data-if="path=a|b"` counts only while the control of that path (a radio, a select, or a
// page-only `data-switch` select such as the brake's kind) has one of those values; otherwise
// it is hidden and left out. `data-kind="points"` reads "t:v" pairs into two arrays, its own
// path (the times) and `data-values` (the values); `data-always` sends a select's value even
// when it is the default (the manoeuvre, which the core needs named).
import { SYSTEMS, formatInput } from './units.js';
import { scenarioValue } from './data.js';
import { parsePairs, formatPairs } from './labels.js';

/** Sets `obj.a.b = value` for path `a.b`. */
export function setPath(obj, path, value) {
  const keys = path.split('.');
  let o = obj;
  for (const k of keys.slice(0, -1)) o = o[k] ??= {};
  o[keys[keys.length - 1]] = value;
}

export function units(form) {
  return form.querySelector('input[name=units]:checked')?.value === 'us' ? 'us' : 'si';
}

/** @returns {any[]} the form's controls (inputs and selects with a `data-path`) */
function controls(form) {
  return [...form.querySelectorAll('[data-path]')];
}

/** The value of the switch `name`: the checked radio or the select of that path, or a `data-switch` select. */
function switchValue(form, name) {
  const radio = form.querySelector(`input[type=radio][data-path="${CSS.escape(name)}"]:checked`);
  if (radio) return radio.value;
  const el = form.querySelector(`select[data-path="${CSS.escape(name)}"], [data-switch="${CSS.escape(name)}"]`);
  return el ? el.value : undefined;
}

/** Whether an element's every `data-if` (its own and its ancestors') holds. */
export function active(form, el) {
  for (let a = el; a && a !== form; a = a.parentElement) {
    const cond = a.dataset?.if;
    if (cond === undefined) continue;
    const [name, values] = cond.split('=');
    if (!values.split('|').includes(switchValue(form, name))) return false;
  }
  return true;
}

/** Shows the fields of the choices made, hides the others (`data-if`). */
export function updateVisibility(form) {
  for (const el of form.querySelectorAll('[data-if]')) el.hidden = !active(form, el);
}

/** A control's default (`data-default`, set by `applyDefaults`); throws when it has none. */
function defaultOf(el) {
  const d = el.dataset.default;
  if (d === undefined) throw new Error(`${el.dataset.path}: no default from the core`);
  return d;
}

/**
 * Shows the core's defaults (`defaults()`, the scenario `{}` as understood) in the form: each
 * control's `data-default` (SI), a number box's placeholder, the default radio and option
 * chosen. A `data-placeholder` in index.html is kept where the default is better said in words
 * (the far slope: that of the entry side). Throws naming the path a control names but the
 * core's scenario does not have.
 *
 * @param {HTMLFormElement} form
 * @param {import('./types.js').Scenario} defaults
 */
export function applyDefaults(form, defaults, optional = {}) {
  for (const el of controls(form)) {
    const path = el.dataset.path;
    // A history's fields are in no default scenario: their defaults are `optional`'s (the
    // core's for an optional field, null for a required one).
    const v = path in optional ? optional[path] : scenarioValue(defaults, path);
    el.dataset.default = String(v);
    if (el.type === 'radio') el.checked = el.value === String(v);
    else if (el.dataset.kind === 'name') el.value = String(v);
    else if (el.dataset.kind === 'bool') el.checked = v === true;
    else if (el.dataset.placeholder !== undefined) el.placeholder = el.dataset.placeholder;
    else if (v === null) el.placeholder = '';
    else if (el.dataset.kind === 'plain') el.placeholder = formatInput(Number(v));
    // lengths and speeds: labelUnits writes the placeholder in the unit system shown
  }
}

/** The SI value of a numeric box, `undefined` when blank, or an error message. */
function readNumber(el, system) {
  const text = el.value.trim();
  if (text === '') return { value: undefined };
  const v = Number(text);
  if (!Number.isFinite(v)) return { error: `${el.dataset.path}: "${text}" is not a number` };
  const kind = el.dataset.kind;
  if (kind === 'length' || kind === 'speed') return { value: SYSTEMS[system][kind].toSi(v) };
  return { value: v };
}

/**
 * Reads the form: `{scenario, given, errors}`. `given` maps each path given to its SI value
 * (what the URL holds); `errors` are [{field, message}] found before the core sees anything
 * (text that is not a number).
 */
export function readForm(form) {
  const system = units(form);
  const scenario = {};
  const given = {};
  const errors = [];
  for (const el of form.querySelectorAll('[data-switch]')) {
    if (active(form, el) && el.value !== el.options[0].value) given[el.dataset.switch] = el.value;
  }
  for (const el of controls(form)) {
    const path = el.dataset.path;
    if (!active(form, el)) continue;
    if (el.dataset.kind === 'points') {
      const text = el.value.trim();
      if (text === '') continue;
      const pairs = parsePairs(text);
      if (pairs === null) {
        errors.push({ field: path, message: `${path}: "${text}" is not t:value pairs (as 0.5:0, 0.8:90)` });
        continue;
      }
      setPath(scenario, path, pairs.times);
      setPath(scenario, el.dataset.values, pairs.values);
      given[path] = formatPairs(pairs.times, pairs.values);
      continue;
    }
    if (el.type === 'radio') {
      if (!el.checked) continue;
      setPath(scenario, path, el.value);
      if (el.value !== defaultOf(el)) given[path] = el.value;
      continue;
    }
    if (el.dataset.kind === 'bool') {
      if (el.checked !== (defaultOf(el) === 'true')) {
        setPath(scenario, path, el.checked);
        given[path] = String(el.checked);
      }
      continue;
    }
    if (el.dataset.kind === 'name') {
      const isDefault = el.value === defaultOf(el);
      if (path === 'vehicle.preset' || el.dataset.always !== undefined || !isDefault) setPath(scenario, path, el.value);
      if (!isDefault) given[path] = el.value;
      continue;
    }
    const r = readNumber(el, system);
    if (r.error) errors.push({ field: path, message: r.error });
    else if (r.value !== undefined) {
      setPath(scenario, path, r.value);
      given[path] = r.value;
    }
  }
  return { scenario, given, errors };
}

/** Fills the form from the URL's query (SI values). */
export function fillFromUrl(form, search) {
  const q = new URLSearchParams(search);
  if (q.get('units') === 'us') form.querySelector('input[name=units][value=us]').checked = true;
  const system = units(form);
  for (const el of form.querySelectorAll('[data-switch]')) {
    if (q.has(el.dataset.switch)) el.value = q.get(el.dataset.switch);
  }
  for (const el of controls(form)) {
    const path = el.dataset.path;
    if (!q.has(path)) continue;
    const raw = q.get(path);
    if (el.dataset.kind === 'points') el.value = raw;
    else if (el.type === 'radio') el.checked = el.value === raw;
    else if (el.dataset.kind === 'bool') el.checked = raw === 'true';
    else if (el.dataset.kind === 'name') el.value = raw;
    else {
      const v = Number(raw);
      const kind = el.dataset.kind;
      el.value = !Number.isFinite(v)
        ? raw
        : formatInput(kind === 'length' || kind === 'speed' ? SYSTEMS[system][kind].fromSi(v) : v);
    }
  }
}

/** The query string of the fields given (SI) and the units. */
export function toQuery(given, system) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(given)) q.set(k, typeof v === 'number' ? String(v) : v);
  if (system === 'us') q.set('units', 'us');
  const s = q.toString();
  return s ? `?${s}` : '';
}

/** Unit labels, and the defaults (`data-default`, SI) as placeholders in the unit system. */
export function labelUnits(form, system) {
  for (const el of controls(form)) {
    const kind = el.dataset.kind;
    if ((kind === 'length' || kind === 'speed') && el.dataset.placeholder === undefined) {
      el.placeholder = formatInput(SYSTEMS[system][kind].fromSi(Number(defaultOf(el))));
    }
  }
  for (const u of form.querySelectorAll('.unit')) u.textContent = SYSTEMS[system][u.dataset.unit].label;
}

/** Converts the numbers in the boxes between unit systems (after the units radio changed). */
export function convertBoxes(form, from, to) {
  for (const el of controls(form)) {
    const kind = el.dataset.kind;
    if (kind !== 'length' && kind !== 'speed') continue;
    const text = el.value.trim();
    if (text === '' || !Number.isFinite(Number(text))) continue;
    el.value = formatInput(SYSTEMS[to][kind].fromSi(SYSTEMS[from][kind].toSi(Number(text))));
  }
  labelUnits(form, to);
}

/** Shows each error beside its field; errors naming no control go to the general line. */
export function showErrors(form, errors, general) {
  for (const el of form.querySelectorAll('.err[data-err-for]')) el.textContent = '';
  for (const el of form.querySelectorAll('[aria-invalid]')) el.removeAttribute('aria-invalid');
  general.textContent = '';
  for (const { field, message } of errors) {
    const slot = form.querySelector(`.err[data-err-for="${CSS.escape(field)}"]`);
    if (slot) {
      slot.textContent = message;
      for (const el of form.querySelectorAll(`[data-path="${CSS.escape(field)}"], [data-values="${CSS.escape(field)}"]`)) el.setAttribute('aria-invalid', 'true');
    } else {
      general.textContent = message;
    }
  }
}
