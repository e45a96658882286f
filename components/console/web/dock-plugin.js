/*
 * The impact docking console's Open MCT plugin (docs/console.md). Everything comes from the
 * console's dictionary (api/dictionary: every numeric and short text field of every topic, with
 * its unit, generated from the IDL and the QoS table): one folder per topic, one telemetry point
 * per field, and the default display, which the page opens on its own. Points are read from
 * api/history (the run's ring, or a recording) and api/events (server-sent events, live).
 * window.DockConsole.values holds the newest value of every point the page has received, so that
 * a test (and a curious operator, in the browser's console) can read what the display shows.
 */
(function () {
  'use strict';
  const NS = 'docking';
  const REALTIME_WINDOW_MS = 60 * 1000;

  // The default display: each panel names its points by dictionary key (nothing else is typed here).
  const PANELS = [
    { id: 'gap', name: 'Probe-latch gap p = x2 - x3 [m]', keys: ['LatchSensor.p'] },
    { id: 'pawl', name: 'Pawl y3 and its open line (y3 >= 0) [m]', keys: ['LatchSensor.y3', 'Console.pawl_open_line'] },
    { id: 'force', name: 'Contact force and actuator command [N]',
      keys: ['ProbeSensor.F_ix', 'ActuatorCommand.F_c_issued', 'ActuatorCommand.F_c_applied'] },
    { id: 'velocity', name: 'Approach velocity: planned and measured [m/s]', keys: ['Console.U_planned', 'RelNavSensor.u_rel'] },
    { id: 'latency', name: 'Sensor-to-command latency [ms]', keys: ['Console.sensor_to_command_latency'] },
    { id: 'verdict', name: 'Impacts and verdict', lad: true,
      keys: ['LatchStatus.verdict_name', 'LatchStatus.contacts', 'LatchStatus.latched', 'LatchStatus.run_complete',
             'ApproachPlan.U_planned', 'LatchStatus.U_rel_pre', 'LatchStatus.U_rel_post_first', 'LatchStatus.t'] },
    { id: 'health', name: 'Health (STARTING 0 .. FAILED 4) and liveliness (1 alive)', lad: true, prefix: ['Console.health', 'Console.alive'] },
    { id: 'faults', name: 'Fault reports', lad: true,
      keys: ['Console.active_faults', 'FaultReport.kind', 'FaultReport.active', 'FaultReport.component', 'FaultReport.detail'] }
  ];

  const api = {
    dictionary: null,
    values: {},        // key -> newest {utc, value}
    received: 0,       // live samples received
    taps: [],          // functions given every live sample, whole (a test's hook)
    listeners: {}      // key -> Set of callbacks
  };

  function id(key) { return { namespace: NS, key: key }; }

  function pointObject(topic, f) {
    return {
      identifier: id(f.key),
      name: f.key + (f.name !== f.field ? ' (' + f.name + ')' : '') + (f.unit && f.unit !== '-' ? ' [' + f.unit + ']' : ''),
      type: 'docking.point', location: NS + ':topic.' + topic.name,
      notes: f.doc, unit: f.unit,
      telemetry: {
        values: [
          { key: 'utc', source: 'utc', name: 'Time', format: 'utc', hints: { domain: 1 } },
          { key: 'value', name: f.name, unit: f.unit === '-' ? undefined : f.unit,
            format: f.format === 'string' ? 'string' : 'number', hints: { range: 1 } }
        ]
      }
    };
  }

  function panelKeys(p, points) {
    if (!p.prefix) return p.keys.filter((k) => points[k]);
    return Object.keys(points).filter((k) => p.prefix.some((x) => k.startsWith(x + '[')));
  }

  function buildObjects(dict) {
    const objects = {}, points = {};
    dict.topics.forEach((t) => t.fields.forEach((f) => { points[f.key] = pointObject(t, f); }));
    Object.assign(objects, points);
    const topics = dict.topics.map((t) => {
      const o = { identifier: id('topic.' + t.name), name: t.name + ' (' + t.type + ')', type: 'folder',
                  location: NS + ':root', composition: t.fields.map((f) => id(f.key)) };
      objects[o.identifier.key] = o;
      return o.identifier;
    });
    const items = PANELS.map((p, i) => {
      const o = { identifier: id('panel.' + p.id), name: p.name, location: NS + ':display',
                  type: p.lad ? 'LadTable' : 'telemetry.plot.overlay',
                  composition: panelKeys(p, points).map(id), configuration: p.lad ? {} : { series: [] } };
      objects[o.identifier.key] = o;
      const col = i % 2, row = Math.floor(i / 2);
      return { type: 'subobject-view', identifier: o.identifier, id: 'item-' + p.id, hasFrame: true,
               x: 1 + col * 47, y: 1 + row * 21, width: 46, height: 20 };
    });
    objects.display = { identifier: id('display'), name: 'Docking ' + dict.docking_id + (dict.source === 'live' ? ': live display' : ': display of the recording'),
                        type: 'layout', location: NS + ':root', composition: items.map((it) => it.identifier),
                        configuration: { items: items, layoutGrid: [10, 10], objectStyles: {} } };
    objects.root = { identifier: id('root'), name: 'Impact docking ' + dict.docking_id + ' (' + dict.source + ')',
                     type: 'folder', location: 'ROOT', composition: [id('display')].concat(topics) };
    return objects;
  }

  // One EventSource for the page; each datum is a sample of one topic with all its points.
  function openStream() {
    const es = new EventSource('api/events');
    es.onmessage = (ev) => {
      JSON.parse(ev.data).forEach((d) => {
        api.received++;
        api.taps.forEach((f) => f(d));
        Object.keys(d.values).forEach((k) => {
          const datum = { utc: d.utc, value: d.values[k] };
          api.values[k] = datum;
          (api.listeners[k] || []).forEach((cb) => cb(datum));
        });
      });
    };
    api.stream = es;
  }

  const telemetry = {
    supportsRequest: (o) => o.identifier.namespace === NS && o.type === 'docking.point',
    supportsSubscribe: (o) => o.identifier.namespace === NS && o.type === 'docking.point',
    request: (o, opts) => {
      const q = new URLSearchParams({ key: o.identifier.key, start: Math.floor(opts.start || 0), end: Math.ceil(opts.end || 9e12) });
      if (opts.strategy === 'latest') q.set('strategy', 'latest');
      return fetch('api/history?' + q).then((r) => r.json()).then((rows) => {
        if (rows.length && !api.values[o.identifier.key]) api.values[o.identifier.key] = rows[rows.length - 1];
        return rows;
      });
    },
    subscribe: (o, cb) => {
      const k = o.identifier.key;
      (api.listeners[k] = api.listeners[k] || new Set()).add(cb);
      return () => api.listeners[k].delete(cb);
    }
  };

  api.install = function (openmct) {
    return fetch('api/dictionary').then((r) => r.json()).then((dict) => {
      api.dictionary = dict;
      const objects = buildObjects(dict);
      openmct.types.addType('docking.point', { name: 'Docking telemetry point', cssClass: 'icon-telemetry' });
      openmct.objects.addRoot(id('root'));
      // in memory only: the views may adjust their objects (a plot its series), nothing is persisted
      const keep = (o) => { objects[o.identifier.key] = o; return Promise.resolve(true); };
      openmct.objects.addProvider(NS, { get: (ident) => Promise.resolve(objects[ident.key]), create: keep, update: keep });
      openmct.telemetry.addProvider(telemetry);
      return fetch('api/status').then((r) => r.json());
    }).then((status) => {
      api.status = status;
      const live = status.source === 'live';
      openmct.install(openmct.plugins.Conductor({
        menuOptions: live
          ? [{ name: 'Realtime', timeSystem: 'utc', clock: 'local', clockOffsets: { start: -REALTIME_WINDOW_MS, end: 2000 } }]
          : [{ name: 'Fixed', timeSystem: 'utc', bounds: { start: Math.floor(status.utc_first), end: Math.ceil(status.utc_last) } }]
      }));
      if (live) openStream();
      // the default display opens on its own
      if (!window.location.hash) window.location.hash = '#/browse/' + NS + ':root/' + NS + ':display';
    });
  };

  window.DockConsole = api;
})();
