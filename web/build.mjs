// Builds the web page into dist/: the protobuf descriptor is generated here from
// proto/tunnelsight.proto (never written by hand), then esbuild bundles src/ with it.
// Usage: node build.mjs [--outdir DIR]. Needs only what `npm ci` installed; downloads nothing.
import { build } from 'esbuild';
import protobuf from 'protobufjs';
import { copyFileSync, mkdirSync, rmSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const outFlag = process.argv.indexOf('--outdir');
const outdir = resolve(outFlag > 0 ? process.argv[outFlag + 1] : join(here, 'dist'));
const protoFile = join(here, '..', 'proto', 'tunnelsight.proto');

// keepCase: the page uses the .proto's own snake_case names, as proto/README.md does.
const root = new protobuf.Root().loadSync(protoFile, { keepCase: true });
root.resolveAll();
const descriptor = JSON.stringify(root.toJSON({ keepComments: false }));

// The descriptor reaches the bundle as the virtual module "tunnelsight:proto".
const protoPlugin = {
  name: 'tunnelsight-proto',
  setup(b) {
    b.onResolve({ filter: /^tunnelsight:proto$/ }, (args) => ({ path: args.path, namespace: 'ts-proto' }));
    b.onLoad({ filter: /.*/, namespace: 'ts-proto' }, () => ({ contents: descriptor, loader: 'json' }));
  },
};

const started = Date.now();
rmSync(outdir, { recursive: true, force: true });
mkdirSync(outdir, { recursive: true });
await build({
  entryPoints: { app: join(here, 'src', 'main.js') },
  bundle: true,
  format: 'esm',
  target: ['es2020'],
  minify: true,
  sourcemap: true,
  outdir,
  plugins: [protoPlugin],
  logLevel: 'warning',
});
copyFileSync(join(here, 'src', 'index.html'), join(outdir, 'index.html'));
console.log(`web: built ${outdir} in ${Date.now() - started} ms`);
