// Usage: npm install fold (once, in any folder on NODE_PATH or beside this script), then
//   node scripts/check-fold.js FILE.fold   (exit 0: every frame read; 1: a frame the viewer cannot build)
// Reads an OriStudio FOLD export with the FOLD project's own library (npm `fold`): frame 0 and
// every file_frames entry resolved by frame_inherit, each turned into the FOLD viewer's model.
const fs = require('fs');
const FOLD = require('fold');
const file = process.argv[2];
const fold = JSON.parse(fs.readFileSync(file, 'utf8'));
function resolve(k) {
  if (k === 0) return fold;
  const fr = fold.file_frames[k - 1];
  if (!fr.frame_inherit) return fr;
  const parent = resolve(fr.frame_parent || 0);
  const out = Object.assign({}, parent, fr);
  delete out.file_frames;
  return out;
}
let bad = 0;
for (let k = 0; k <= fold.file_frames.length; ++k) {
  const f = resolve(k);
  const m = FOLD.viewer.makeModel(f);
  const nv = m.vs.length, nf = m.fs.length, ne = Object.keys(m.es).length;
  const finite = m.vs.every(v => v.cs.length === 3 && v.cs.every(Number.isFinite));
  const normals = m.fs.every(fc => fc.n.every(Number.isFinite));
  const ok = nv === f.vertices_coords.length && nf === f.faces_vertices.length && ne === f.edges_vertices.length && finite && normals &&
             f.edges_foldAngle.length === f.edges_vertices.length;
  if (!ok) bad++;
  if (k < 2 || k === fold.file_frames.length || !ok)
    console.log(`frame ${k}: ${nv} vertices, ${ne} edges, ${nf} faces, finite ${finite}, face normals ${normals}: ${ok ? 'ok' : 'BAD'}`);
}
// Origami Simulator's import path (js/importer.js) first runs FOLD's converters on the top level.
const top = JSON.parse(JSON.stringify(fold));
FOLD.convert.edges_vertices_to_vertices_vertices_unsorted(top);
console.log('vertices_vertices:', top.vertices_vertices.length, 'entries');
console.log(bad ? `${bad} frames BAD` : `all ${fold.file_frames.length + 1} frames read`);
process.exit(bad ? 1 : 0);
