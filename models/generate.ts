// Writes the committed MJCF scenes from the body parameter table: `npm run model`.
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { COMMITTED_SCENES } from '../src/body/committed-scenes';
import { generateSceneMjcf } from '../src/body/mjcf';

for (const [file, opts] of Object.entries(COMMITTED_SCENES)) {
  const path = fileURLToPath(new URL(file, import.meta.url));
  writeFileSync(path, generateSceneMjcf(opts));
  console.log(`wrote models/${file}`);
}
