// The BVH read-back check of issue #4: loads a BVH file with three.js's BVHLoader (as a web
// viewer would), poses the skeleton at every frame through an AnimationMixer, computes every
// bone's world position, maps it back to room metres (BVH (X, Y, Z) cm = room (y, z, x)) and
// compares every body joint of every frame with the frames file (JSON Lines, docs/outputs.md).
//
// usage: node bvh_readback.mjs NODE_MODULES BVH FRAMES FIGURE [TOLERANCE_M]
// Prints one JSON line {"frames":..,"joints":..,"max_error_m":..,"worst":{..}} and exits
// 0 when every error is within the tolerance (default 1e-4 m), 1 when not, 2 on bad input,
// 3 when three.js cannot be loaded.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [modulesDir, bvhPath, framesPath, figure, toleranceText = '0.0001'] = process.argv.slice(2);
if (!modulesDir || !bvhPath || !framesPath || !figure) {
  console.error('usage: node bvh_readback.mjs NODE_MODULES BVH FRAMES FIGURE [TOLERANCE_M]');
  process.exit(2);
}
const tolerance = Number(toleranceText);

let THREE;
let BVHLoader;
try {
  const threeUrl = pathToFileURL(join(modulesDir, 'three', 'build', 'three.module.js')).href;
  const loaderUrl = pathToFileURL(
      join(modulesDir, 'three', 'examples', 'jsm', 'loaders', 'BVHLoader.js')).href;
  THREE = await import(threeUrl);
  ({ BVHLoader } = await import(loaderUrl));
} catch (e) {
  console.error(`bvh_readback: cannot load three.js from ${modulesDir} (${e.message}); ` +
                'install it with scripts/setup.sh --test');
  process.exit(3);
}

function fail(message) {
  console.error(`bvh_readback: ${message}`);
  process.exit(2);
}

// BVHLoader reports malformed files with console.error and carries on: treat that as failure.
const loaderErrors = [];
const consoleError = console.error;
console.error = (...args) => loaderErrors.push(args.join(' '));
const { skeleton, clip } = new BVHLoader().parse(readFileSync(bvhPath, 'utf8'));
console.error = consoleError;
if (loaderErrors.length > 0) fail(`BVHLoader: ${loaderErrors.join('; ')}`);

const frames = readFileSync(framesPath, 'utf8').split('\n').filter((l) => l.length > 0)
    .map((l) => JSON.parse(l));
const times = clip.tracks[0].times;
if (times.length !== frames.length) {
  fail(`${times.length} BVH frames, ${frames.length} lines in the frames file`);
}

const bones = new Map();
for (const bone of skeleton.bones) {
  if (bone.name !== 'ENDSITE') bones.set(bone.name, bone);
}
const root = skeleton.bones[0];
const mixer = new THREE.AnimationMixer(root);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;
action.play();

let maxError = 0;
let worst = null;
let joints = 0;
const world = new THREE.Vector3();
for (let i = 0; i < frames.length; ++i) {
  // One figure: its members at the top of the frame; several: nested by name (docs/outputs.md).
  const figureFrame = frames[i].figures ? frames[i].figures[figure] : (frames[i].figure === figure ? frames[i] : undefined);
  if (!figureFrame) fail(`frame ${i} has no figure ${figure}`);
  action.reset();
  action.play();
  mixer.setTime(times[i]);
  root.updateMatrixWorld(true);
  joints = 0;
  for (const [name, expected] of Object.entries(figureFrame.joints)) {
    if (name === 'center_of_gravity') continue;  // not a joint of the body tree
    const bone = bones.get(name);
    if (!bone) fail(`the BVH has no joint ${name}`);
    bone.getWorldPosition(world);
    const room = [world.z / 100, world.x / 100, world.y / 100];
    const error = Math.hypot(room[0] - expected[0], room[1] - expected[1], room[2] - expected[2]);
    ++joints;
    if (error > maxError || worst === null) {
      maxError = Math.max(maxError, error);
      worst = { frame: i, joint: name, error };
    }
  }
}
console.log(JSON.stringify({ frames: frames.length, joints, max_error_m: maxError, worst }));
process.exit(maxError <= tolerance ? 0 : 1);
