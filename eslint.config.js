// ESLint (typescript-eslint's strict, type-checked rules) over the app, tests, benches and tools; formatting is
// Prettier's (eslint-config-prettier turns the rules that would fight it off).
import js from '@eslint/js';
import prettier from 'eslint-config-prettier';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  {
    ignores: [
      'dist/',
      'build/',
      'node_modules/',
      'public/',
      'bench/.venv/',
      'bench/results/',
      'test-results/',
      'wasm/',
      'firmware/',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.strictTypeChecked,
  {
    languageOptions: { parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname } },
    rules: {
      // Numbers in template literals are how every message and HUD line is written.
      '@typescript-eslint/restrict-template-expressions': ['error', { allowNumber: true, allowBoolean: true }],
      // Non-null assertions mark facts the types cannot carry (a key set just above, a test's known result).
      '@typescript-eslint/no-non-null-assertion': 'off',
      // Without noUncheckedIndexedAccess (tsconfig) this rule calls every indexed read non-nullish, and it cannot see
      // fields that async callbacks change (a worker's `latest` request): too many false reports to keep.
      '@typescript-eslint/no-unnecessary-condition': 'off',
      // Concise arrow callbacks that return a void call (`() => resolve()`) read better than braces.
      '@typescript-eslint/no-confusing-void-expression': 'off',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  { files: ['**/*.js', '**/*.mjs'], ...tseslint.configs.disableTypeChecked },
  prettier,
);
