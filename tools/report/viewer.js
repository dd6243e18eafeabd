// The animation player of deformplan's report.html. The page inlines this bundle (three.js,
// its GLTFLoader and OrbitControls, and this file) and the plan as embedded glTF text in
// <script id="deformplan-gltf" type="application/json">, so it opens from disk with no server.
//
// The glTF (core/export/gltf_export.h) has one node per frame, frame_NNNN, shown only during
// [t_i, t_{i+1}) by a STEP scale track. The player drives the clip's time itself: play/pause
// advance it at the plan's rate and the slider sets it to t_i = i h.
//
// For tests, window.deformplan exposes: frames (the clip's frame count), timeStep, ready, and
// setFrame(i), visibleFrame(), setBodyVisible(on).
import * as THREE from 'three';
import {GLTFLoader} from 'three/examples/jsm/loaders/GLTFLoader.js';
import {OrbitControls} from 'three/examples/jsm/controls/OrbitControls.js';

const kBackground = 0xf2f2f0;

// The frame_NNNN nodes by frame index.
function frameNodes(root) {
  const nodes = [];
  root.traverse((node) => {
    const match = /^frame_(\d+)$/.exec(node.name);
    if (match) nodes[Number(match[1])] = node;
  });
  return nodes;
}

// The world-space box of every frame's body (frames are hidden by a zero scale, so the box
// is taken from their geometry with the scale ignored).
function motionBox(nodes) {
  const box = new THREE.Box3();
  const matrix = new THREE.Matrix4();
  for (const node of nodes) {
    node.traverse((mesh) => {
      if (!mesh.isMesh) return;
      mesh.geometry.computeBoundingBox();
      matrix.copy(node.parent.matrixWorld);
      box.union(mesh.geometry.boundingBox.clone().applyMatrix4(matrix));
    });
  }
  return box;
}

function start(container, controlsRoot) {
  const text = document.getElementById('deformplan-gltf').textContent;
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const width = container.clientWidth || 800;
  const height = container.clientHeight || 500;
  renderer.setSize(width, height);
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(kBackground);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(3, 6, 4);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, width / height, 0.01, 1000);
  const orbit = new OrbitControls(camera, renderer.domElement);

  const slider = controlsRoot.querySelector('#frame');
  const label = controlsRoot.querySelector('#frame-label');
  const button = controlsRoot.querySelector('#play');
  const api = {frames: 0, timeStep: 0, ready: false};
  window.deformplan = api;

  new GLTFLoader().parse(text, '', (gltf) => {
    scene.add(gltf.scene);
    scene.updateMatrixWorld(true);
    const clip = gltf.animations[0];
    const nodes = frameNodes(gltf.scene);
    const timeStep = gltf.scene.userData.deformplan_time_step;
    api.frames = clip ? clip.tracks.length : 0;
    api.timeStep = timeStep;
    const mixer = new THREE.AnimationMixer(gltf.scene);
    const action = mixer.clipAction(clip);
    action.play();
    action.paused = true;

    const box = motionBox(nodes);
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() * 0.5, 1e-3);
    camera.position.copy(centre).add(new THREE.Vector3(1.6, 0.9, 2.2).multiplyScalar(radius * 1.4));
    camera.near = radius / 100;
    camera.far = radius * 100;
    camera.updateProjectionMatrix();
    orbit.target.copy(centre);
    orbit.update();

    let frame = 0;
    let playing = true;
    let clock = 0;
    const show = (i) => {
      frame = Math.max(0, Math.min(api.frames - 1, i));
      // The middle of [t_i, t_{i+1}) so the STEP keys resolve to frame i.
      action.time = (frame + 0.5) * timeStep;
      mixer.update(0);
      slider.value = String(frame);
      label.textContent = `frame ${frame} / ${api.frames - 1}, t = ${(frame * timeStep).toFixed(3)} s`;
    };
    slider.max = String(api.frames - 1);
    slider.addEventListener('input', () => {
      playing = false;
      button.textContent = 'play';
      show(Number(slider.value));
    });
    button.addEventListener('click', () => {
      playing = !playing;
      button.textContent = playing ? 'pause' : 'play';
    });
    button.textContent = 'pause';
    api.setFrame = (i) => {
      playing = false;
      button.textContent = 'play';
      show(i);
      renderer.render(scene, camera);
    };
    api.visibleFrame = () => nodes.findIndex((node) => node.scale.x > 0);
    api.setBodyVisible = (on) => {
      for (const node of nodes) node.visible = on;
      renderer.render(scene, camera);
    };
    show(0);
    let last = performance.now();
    renderer.setAnimationLoop((now) => {
      if (playing) {
        clock += (now - last) / 1000;
        if (clock >= timeStep) {
          show((frame + Math.floor(clock / timeStep)) % api.frames);
          clock %= timeStep;
        }
      }
      last = now;
      orbit.update();
      renderer.render(scene, camera);
    });
    api.ready = true;
  }, (error) => {
    console.error('deformplan report: cannot load the animation:', error);
  });
}

window.addEventListener('DOMContentLoaded', () => {
  start(document.getElementById('viewer'), document.getElementById('viewer-controls'));
});
