// The trace as Chrome DevTools reads it (issue 16): loads a Chrome trace with DevTools' own
// trace engine (npm @paulirish/trace_engine, which binds a flow point to the slice of the same
// ts, pid, tid and category) and counts what it built.
//
// usage: node trace_engine.mjs NODE_MODULES TRACE
// Prints one JSON line {"flows":..,"bound":..} and exits 0; 2 on bad input, 3
// when the engine cannot be loaded.
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [modulesDir, tracePath] = process.argv.slice(2);
if (!modulesDir || !tracePath) {
  console.error('usage: node trace_engine.mjs NODE_MODULES TRACE');
  process.exit(2);
}
let analyze;
try {
  const url = pathToFileURL(join(modulesDir, '@paulirish', 'trace_engine', 'analyze-trace.mjs'));
  ({ analyzeTrace: analyze } = await import(url.href));
} catch (e) {
  console.error(`cannot load @paulirish/trace_engine from ${modulesDir}: ${e}`);
  process.exit(3);
}
const { parsedTrace } = await analyze(tracePath);
const data = parsedTrace.data ?? parsedTrace;
const flows = data.Flows.flows;
console.log(JSON.stringify({
  flows: flows.length,
  // A flow the engine built has its two ends bound to slices.
  bound: flows.filter((f) => f.length >= 2).length,
}));
