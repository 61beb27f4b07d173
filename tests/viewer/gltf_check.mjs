// The glTF checks of issue #18, for each file given: the Khronos glTF validator (npm
// gltf-validator) must report no error and no warning; three.js's GLTFLoader (as a web viewer
// loads it) then reads the file, an AnimationMixer plays its animation to every keyframe time,
// and every joint node's world position, mapped back to room metres (glTF (x, y, z) = room
// (y, z, x)), is compared with the frames file (JSON Lines, docs/outputs.md). Joint nodes are
// found by their extras (three.js userData): {figure, joint}.
//
// usage: node gltf_check.mjs NODE_MODULES TOLERANCE_M GLTF FRAMES [GLTF FRAMES ...]
// Prints one JSON line per file {"file","errors","warnings","infos","frames","figures",
// "joints","max_error_m","worst"} and exits 0 when every file is valid and within the
// tolerance, 1 when not, 2 on bad input, 3 when the packages cannot be loaded.
import { readFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [modulesDir, toleranceText, ...pairs] = process.argv.slice(2);
if (!modulesDir || !toleranceText || pairs.length === 0 || pairs.length % 2 !== 0) {
  console.error('usage: node gltf_check.mjs NODE_MODULES TOLERANCE_M GLTF FRAMES [GLTF FRAMES ...]');
  process.exit(2);
}
const tolerance = Number(toleranceText);

// three.js's FileLoader (which loads a .gltf's data URI) reports progress with the browser's
// ProgressEvent, which Node 20 lacks.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, init);
  }
};

let THREE;
let GLTFLoader;
let validator;
try {
  const url = (...p) => pathToFileURL(join(modulesDir, ...p)).href;
  THREE = await import(url('three', 'build', 'three.module.js'));
  ({ GLTFLoader } = await import(url('three', 'examples', 'jsm', 'loaders', 'GLTFLoader.js')));
  validator = (await import(url('gltf-validator', 'index.js'))).default;
} catch (e) {
  console.error(`gltf_check: cannot load three.js or gltf-validator from ${modulesDir} ` +
                `(${e.message}); install them with scripts/setup.sh --test`);
  process.exit(3);
}

function framesOf(path) {
  return readFileSync(path, 'utf8').split('\n').filter((l) => l.length > 0)
      .map((l) => JSON.parse(l));
}

// One figure: its members at the top of the frame; several: nested by name (docs/outputs.md).
function figureFrame(frame, figure) {
  if (frame.figures) return frame.figures[figure];
  return frame.figure === figure ? frame : undefined;
}

async function validate(path, bytes) {
  const report = await validator.validateBytes(new Uint8Array(bytes), {
    uri: basename(path),
    maxIssues: 20,
    externalResourceFunction: () => Promise.reject(new Error('no external resources')),
  });
  return report.issues;
}

function parse(bytes, path) {
  const data = path.endsWith('.gltf') ? bytes.toString('utf8')
      : bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => new GLTFLoader().parse(data, '', resolve, reject));
}

function compare(gltf, frames) {
  const scene = gltf.scene;
  const joints = [];
  scene.traverse((o) => { if (o.userData.joint) joints.push(o); });
  const figures = new Set(joints.map((o) => o.userData.figure));
  const clip = gltf.animations[0];
  const times = clip.tracks[0].times;
  if (times.length !== frames.length) {
    throw new Error(`${times.length} keyframes, ${frames.length} lines in the frames file`);
  }
  const mixer = new THREE.AnimationMixer(scene);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const world = new THREE.Vector3();
  let maxError = 0;
  let worst = null;
  for (let i = 0; i < frames.length; ++i) {
    action.reset();
    action.play();
    mixer.setTime(times[i]);
    scene.updateMatrixWorld(true);
    for (const o of joints) {
      const f = figureFrame(frames[i], o.userData.figure);
      if (!f) throw new Error(`frame ${i} has no figure ${o.userData.figure}`);
      const expected = f.joints[o.userData.joint];
      if (!expected) throw new Error(`the frames have no joint ${o.userData.joint}`);
      o.getWorldPosition(world);
      const error = Math.hypot(world.z - expected[0], world.x - expected[1], world.y - expected[2]);
      if (worst === null || error > maxError) {
        maxError = Math.max(maxError, error);
        worst = { frame: i, figure: o.userData.figure, joint: o.userData.joint, error };
      }
    }
  }
  return { frames: frames.length, figures: figures.size, joints: joints.length, maxError, worst };
}

let ok = true;
for (let k = 0; k < pairs.length; k += 2) {
  const [path, framesPath] = [pairs[k], pairs[k + 1]];
  const bytes = readFileSync(path);
  const issues = await validate(path, bytes);
  const line = { file: path, errors: issues.numErrors, warnings: issues.numWarnings,
                 infos: issues.numInfos, hints: issues.numHints };
  if (issues.numErrors + issues.numWarnings > 0) {
    line.messages = issues.messages.filter((m) => m.severity <= 1);
    ok = false;
  }
  try {
    const r = compare(await parse(bytes, path), framesOf(framesPath));
    Object.assign(line, { frames: r.frames, figures: r.figures, joints: r.joints,
                          max_error_m: r.maxError, worst: r.worst });
    if (!(r.maxError <= tolerance) || r.joints === 0) ok = false;
  } catch (e) {
    line.readback_error = String(e.message ?? e);
    ok = false;
  }
  console.log(JSON.stringify(line));
}
process.exit(ok ? 0 : 1);
