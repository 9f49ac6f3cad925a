/**
 * Plain-language hints for the common GLSL ES 3.00 mistakes, matched on the driver's message
 * (ANGLE's and glslangValidator's wording; both follow the ESSL 3.00 spec's terms). The first
 * rule that matches gives the hint; a message no rule knows gets none.
 */
interface HintRule {
  test: RegExp;
  hint: string;
}

const HINT_RULES: readonly HintRule[] = [
  {
    test: /'texture2D'|'textureCube'|'texture2DLod'/,
    hint: 'GLSL ES 3.00 has one texture() for every sampler type: write texture(sampler, uv) instead of texture2D / textureCube.',
  },
  {
    test: /'gl_FragColor'|'gl_FragData'/,
    hint: 'GLSL ES 3.00 has no gl_FragColor: a fragment shader declares `out vec4 color;` and writes it. Here you write functions; the material shader writes the colour.',
  },
  {
    test: /[Nn]o precision specified/,
    hint: 'A fragment shader must say how precise float is: `precision highp float;` at the top (the playground writes it; a shader of your own needs it).',
  },
  {
    test: /(operand|argument)s? of type '[^']*int[^']*'.*'[^']*float[^']*'|'[^']*float[^']*'.*(operand|argument)s? of type '[^']*int[^']*'|wrong operand types.*int.*float|wrong operand types.*float.*int/,
    hint: 'GLSL never mixes int and float in arithmetic: write 1.0 instead of 1, or convert with float(i).',
  },
  {
    test: /cannot convert|no acceptable conversion|implicit conversion|cannot be implicitly converted/,
    hint: 'GLSL ES has no implicit conversions: an int literal is not a float (write 2.0, not 2), and vec3 and float do not mix without vec3(x).',
  },
  {
    test: /function return is not matching type|return.*type/i,
    hint: "The returned value's type must be the function's return type exactly (float vs vec3, int vs float).",
  },
  {
    test: /no matching overloaded function found/,
    hint: 'No function of that name takes these argument types: check the count and the types (float vs vec3, int vs float), or #include the library file that defines it.',
  },
  {
    test: /undeclared identifier/,
    hint: 'Not declared before this line: a typo, a variable declared later or in another block, or a library function whose file you need to #include.',
  },
  {
    test: /syntax error/,
    hint: 'The compiler could not read this: often a missing ; or ) at the end of the line before, or a brace too many.',
  },
  {
    test: /dimension mismatch|not enough data provided|too many arguments/,
    hint: 'The sizes do not match: a vec3 needs three components (vec3(x) repeats one), and float = vec3 is not allowed.',
  },
  {
    test: /already has a body|redefinition/,
    hint: 'This function is defined twice: once is enough (the library one is replaced by yours when the signature matches).',
  },
];

/** The hint for a driver message, if one of the common mistakes explains it. */
export function hintFor(message: string): string | undefined {
  return HINT_RULES.find((r) => r.test.test(message))?.hint;
}
