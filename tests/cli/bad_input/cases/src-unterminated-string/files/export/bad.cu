void f(void)
{
  const char *s = "no closing quote;
}
