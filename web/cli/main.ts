// hedgehog: the command line over the WebAssembly core (formats.md, "Command line").
// Exit status 0 on success, 2 on bad input (message on stderr, nothing written), 1 otherwise.
import { CoreError } from '../core/core.js';
import { loadCore } from '../core/load-node.js';
import { InputError } from '../design/errors.js';
import { MeshError } from '../engine/obj-mesh.js';
import { UsageError } from './args.js';
import { benchCommand } from './bench.js';
import { importCommand } from './import-command.js';
import { editCommand, evalCommand, presetCommand, simulateCommand } from './commands.js';
import { linkCommand } from './link-command.js';
import { ensembleCommand } from './ensemble-command.js';
import { statsCommand } from './stats-command.js';
import { landCommand } from './land-command.js';
import { followCommand } from './follow-command.js';
import { sceneCommand } from './scene-command.js';
import { mergeCommand } from './merge-command.js';

const USAGE = `usage: hedgehog <command> [options]
  preset NAME [-o design.json]          a preset's design (--list lists them)
  eval design.json --dirs dirs.json     c_F and c_T at the directions
  edit design.json --op edit.json [-o out.json]
                                        apply one edit, history appended
  simulate design.json [-o out.json|out.csv|out.glb] [--exact]
                                        the falling motion
  import MESH [--scale S] [--up y|z] [--material auto|thin|solid] [--density D]
       [--no-surface-panels] [-o design.json]
                                        a design from an OBJ, STL or glTF/GLB mesh
  stats design.json                     the fall's motion statistics
  ensemble design.json [--count 32] [--seed 1] [--tilt 10] [--spin 0] [--throw 0]
                                        falls from perturbed starts
  scene scene.json [-o out.glb|out.json|out.csv|out.usda|out.usdz] [--threads N]
       [--shard i/n]                    many bodies falling together (a scene file);
                                        --shard: the objects i-1, i-1+n, … only
  merge PART… -o out.json|out.usda|out.glb
                                        the shards of one scene joined
  land design.json --at X,Z [--time T] [--free tilt,spin,throw,wind-seed] [--tol 0.02]
       [-o out.json]                    a start that lands there (one params entry)
  follow design.json --path target.csv [-o out.json]
                                        fit the fall to a target path (history entries)
  link design.json [--base URL]         the design's share link
  link --decode LINK [-o design.json]   the design a share link holds
  bench [--json]                        benchmark figures (targets.md)
`;

const COMMANDS = {
  preset: presetCommand,
  eval: evalCommand,
  edit: editCommand,
  simulate: simulateCommand,
  link: linkCommand,
  import: importCommand,
  bench: benchCommand,
  stats: statsCommand,
  ensemble: ensembleCommand,
  land: landCommand,
  follow: followCommand,
  scene: sceneCommand,
  merge: mergeCommand,
} as const;

function isBadInput(error: unknown): boolean {
  return (
    error instanceof InputError ||
    error instanceof UsageError ||
    error instanceof CoreError ||
    error instanceof MeshError
  );
}

export async function main(argv: string[]): Promise<number> {
  const [name, ...rest] = argv;
  if (!name || name === '--help' || name === '-h' || name === 'help') {
    process.stdout.write(USAGE);
    return name ? 0 : 2;
  }
  const command = COMMANDS[name as keyof typeof COMMANDS];
  if (!command) {
    process.stderr.write(`hedgehog: unknown command "${name}"\n${USAGE}`);
    return 2;
  }
  try {
    await command(await loadCore(), rest);
    return 0;
  } catch (error) {
    const message = error instanceof Error ? error.message : String(error);
    process.stderr.write(`hedgehog ${name}: ${message}\n`);
    return isBadInput(error) ? 2 : 1;
  }
}
