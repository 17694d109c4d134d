// Display units. The simulator is SI throughout; these convert for display and input only.
export const FT_PER_M = 1 / 0.3048;
export const KMH_PER_MPS = 3.6;
export const MPH_PER_KMH = 1 / 1.609344;

export const SYSTEMS = {
  si: {
    length: { label: 'm', fromSi: (m) => m, toSi: (v) => v },
    // Input speeds are km/h in the scenario (encroachment.speed_kmh).
    speed: { label: 'km/h', fromSi: (kmh) => kmh, toSi: (v) => v },
  },
  us: {
    length: { label: 'ft', fromSi: (m) => m * FT_PER_M, toSi: (ft) => ft / FT_PER_M },
    speed: { label: 'mph', fromSi: (kmh) => kmh * MPH_PER_KMH, toSi: (mph) => mph / MPH_PER_KMH },
  },
};

/** Converters for plotted quantities: lengths in m, speeds in m/s, given the unit system. */
export function display(system) {
  const us = system === 'us';
  return {
    lengthLabel: us ? 'ft' : 'm',
    speedLabel: us ? 'mph' : 'km/h',
    len: (m) => (us ? m * FT_PER_M : m),
    speed: (mps) => (us ? mps * KMH_PER_MPS * MPH_PER_KMH : mps * KMH_PER_MPS),
  };
}

/** A number for an input box: at most 6 significant digits, no trailing zeros. */
export function formatInput(v) {
  if (!Number.isFinite(v)) return '';
  return String(Number(v.toPrecision(6)));
}
