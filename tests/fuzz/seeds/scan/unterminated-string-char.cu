void f(void)
{
  const char *s = "no end;
  char c = '\'
}
