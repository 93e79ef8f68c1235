// `npx tsx tools/write-headers.ts`: writes public/_headers (static hosting) from tools/headers.ts.
import { writeFileSync } from 'node:fs';
import { HEADERS_FILE_PATH, headersFile } from './headers';

writeFileSync(HEADERS_FILE_PATH, headersFile());
console.log(`wrote ${HEADERS_FILE_PATH}`);
