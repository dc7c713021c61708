// The scene's seeded generator is the design layer's splitmix64 (web/design/splitmix64.ts),
// the one the gusts use: re-exported under the scene's name.
export { splitmix64, splitmixRandom as sceneRandom } from '../design/splitmix64.js';
