// The computations run here, off the page's thread, so that a large file or a
// long simulation never freezes the page. Messages in:
//   {id, bytes, options}                       texture metrics (`analyse`, of a
//                                              profile or an area scan)
//   {id, kind: 'rrc', bytes, request}          metrics and rolling resistance
//                                              (`rrc`, either shape)
//   {id, kind: 'tyre', spec}                   the tyre model's summary
//   {id, kind: 'bands', bytes, request, gain_db}  the band sensitivity
//   {id, kind: 'road-fit', bytes, request}     a road FRF fitted (`road_fit`)
//   {id, kind: 'campaign', bytes, files, request}  a campaign table (bytes), its
//                                              profiles {name: Uint8Array} (`campaign`)
// out: {id, progress} while a simulation runs, then {id, ok, report | error}.
// The page terminates the worker to cancel.

import init, {
  analyse, band_study, campaign, road_fit, rrc, tyre_summary, version,
} from '../pkg/texroll.js';

const ready = init();

function run({ id, kind, bytes, files, options, request, spec, gain_db }) {
  switch (kind ?? 'metrics') {
    case 'metrics': {
      const data = new Uint8Array(bytes);
      return analyse(data, options);
    }
    case 'rrc': {
      const data = new Uint8Array(bytes);
      const report = (progress) => {
        self.postMessage({ id, progress });
        return true;
      };
      return rrc(data, request, report);
    }
    case 'tyre':
      return tyre_summary(spec);
    case 'bands':
      return band_study(new Uint8Array(bytes), request, gain_db, (progress) => {
        self.postMessage({ id, progress });
        return true;
      });
    case 'road-fit':
      return road_fit(new Uint8Array(bytes), request);
    case 'campaign':
      return campaign(new Uint8Array(bytes), files ?? {}, request, (done, total) => {
        self.postMessage({ id, progress: { done, total } });
        return true;
      });
    default:
      throw new Error(`unknown request kind \`${kind}\``);
  }
}

self.onmessage = async ({ data }) => {
  const { id } = data;
  try {
    await ready;
    const started = performance.now();
    const report = run(data);
    self.postMessage({ id, ok: true, report, ms: performance.now() - started, version: version() });
  } catch (e) {
    self.postMessage({ id, ok: false, error: typeof e === 'string' ? e : (e?.message ?? String(e)) });
  }
};
