// Plays a VRM Animation (.vrma) on a VRM avatar (.vrm) with three-vrm, as a web page
// would: three.js's GLTFLoader with three-vrm's loader plugins, the clip built by
// createVRMAnimationClip, the avatar updated at 30 fps. Prints one JSON object: the
// presets the animation drives, whether it has a look-at track, the avatar's
// expressions, the largest weight each driven preset reached on the avatar, and the
// largest morph-target influence of its meshes.
//
//   MIEN_THREE_VRM_DIR=target/three-vrm node tests/support/three_vrm.mjs A.vrma B.vrm
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const dir = path.resolve(process.env.MIEN_THREE_VRM_DIR ?? 'target/three-vrm', 'node_modules');
const load = (p) => import(pathToFileURL(path.join(dir, p)).href);
const THREE = await load('three/build/three.module.js');
const { GLTFLoader } = await load('three/examples/jsm/loaders/GLTFLoader.js');
const { VRMLoaderPlugin } = await load('@pixiv/three-vrm/lib/three-vrm.module.js');
const { VRMAnimationLoaderPlugin, createVRMAnimationClip } = await load(
  '@pixiv/three-vrm-animation/lib/three-vrm-animation.module.js',
);

const parse = (file, Plugin) =>
  new Promise((resolve, reject) => {
    const loader = new GLTFLoader();
    loader.register((parser) => new Plugin(parser));
    const bytes = fs.readFileSync(file);
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    loader.parse(buffer, '', resolve, reject);
  });

const [vrmaFile, vrmFile] = process.argv.slice(2);
const animation = (await parse(vrmaFile, VRMAnimationLoaderPlugin)).userData.vrmAnimations[0];
const vrm = (await parse(vrmFile, VRMLoaderPlugin)).userData.vrm;
const presets = [...animation.expressionTracks.preset.keys()];
const mixer = new THREE.AnimationMixer(vrm.scene);
mixer.clipAction(createVRMAnimationClip(animation, vrm)).play();
const peaks = Object.fromEntries(presets.map((p) => [p, 0]));
let influence = 0;
for (let t = 0; t <= animation.duration; t += 1 / 30) {
  mixer.setTime(t);
  vrm.update(0);
  for (const p of presets) peaks[p] = Math.max(peaks[p], vrm.expressionManager.getValue(p) ?? 0);
  vrm.scene.traverse((o) => {
    if (o.morphTargetInfluences) influence = Math.max(influence, ...o.morphTargetInfluences);
  });
}
console.log(
  JSON.stringify({
    presets,
    look_at: animation.lookAtTrack != null,
    avatar_expressions: vrm.expressionManager.expressions.map((e) => e.expressionName),
    peaks,
    influence,
  }),
);
