// A small argument reader for the hedgehog command: positionals, `--flag value`, `-o value`
// and boolean flags, with unknown options refused.

export class UsageError extends Error {
  override name = 'UsageError';
}

export interface ParsedArgs {
  positionals: string[];
  options: Map<string, string | true>;
}

/** `valued` names options that take a value; `booleans` those that do not. */
export function parseArgs(argv: string[], valued: string[], booleans: string[] = []): ParsedArgs {
  const positionals: string[] = [];
  const options = new Map<string, string | true>();
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg.startsWith('-') && arg !== '-') {
      if (valued.includes(arg)) {
        const value = argv[++i];
        if (value === undefined) throw new UsageError(`${arg} needs a value`);
        options.set(arg, value);
      } else if (booleans.includes(arg)) {
        options.set(arg, true);
      } else {
        throw new UsageError(`unknown option ${arg}`);
      }
    } else {
      positionals.push(arg);
    }
  }
  return { positionals, options };
}

export function stringOption(args: ParsedArgs, name: string): string | undefined {
  const value = args.options.get(name);
  return typeof value === 'string' ? value : undefined;
}
